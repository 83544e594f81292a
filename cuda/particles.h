// Particle kinds, the host-side particle set, and the structure-of-arrays view kernels use.
#pragma once

#include <cfloat>
#include <cstdint>
#include <vector>

#include "platform.h"

namespace strata {

/// What a particle is. Stored as a float in pos.w so neighbour loops read it with the position.
enum class ParticleKind : int {
    Fluid = 0,      ///< SPH water
    Solute = 1,     ///< erodible rock: an Akinci boundary particle that can dissolve
    Boundary = 2,   ///< static, non-erodible boundary (bedrock shell, box walls)
    Dissolved = 3,  ///< left the solid; kept at the end of the arrays for the record
    /// A river's reserve: water waiting at its inflow until its emission time (dissolvedAt),
    /// inactive like Dissolved (RiverExchangeAt turns it into Fluid).
    Reserve = 4,
    /// Water that left through a river's open outflow (dissolvedAt = when): counted, inactive.
    Drained = 5,
};

/// E0 that marks rock the scene holds fixed (kind Solute): the non-erodible shell that closes the
/// sampled band from below, closed nodata columns and non-erodible layers. It never dissolves,
/// and it anchors the rock's components (rock_components.h). Erodible rock with an infinite E0
/// never dissolves either, but is not fixed: undercut, it breaks off.
constexpr float kFixedRockActivation = FLT_MAX;

STRATA_HD inline int KindOf(const Vec4& pos) { return int(pos.w); }
STRATA_HD inline bool IsSolid(int kind) { return kind == 1 || kind == 2; }
/// Dissolved, Reserve and Drained particles take no part in a step: they sort to the end of
/// the arrays and are nobody's neighbours.
STRATA_HD inline bool IsInactive(int kind) { return kind >= int(ParticleKind::Dissolved); }

/// Host copy of a particle set: what scenes build and what the simulation hands back.
/// Positions are local coordinates (metres, relative to the scene origin).
struct HostParticles {
    std::vector<Vec4> pos;           ///< x, y, z, kind
    std::vector<Vec4> vel;           ///< vx, vy, vz, unused
    std::vector<float> activation;   ///< E0 (J/kg = m^2/s^2, cuda/dissolution_params.h)
    std::vector<float> energy;       ///< accumulated excitation E_s
    std::vector<int32_t> layer;      ///< stratum index for solute/boundary, -1 for fluid
    std::vector<float> dissolvedAt;  ///< simulated time of dissolution, -1 while solid
    std::vector<uint32_t> id;        ///< creation index: stable across the per-step re-sorting
    std::vector<float> density;      ///< fluid density (output only; empty on input)
    std::vector<float> pressure;     ///< fluid pressure in Pa (output only; empty on input)

    size_t size() const { return pos.size(); }
    void Add(Vec3 x, ParticleKind kind, int32_t layerId = -1, float e0 = 0.0f) {
        pos.push_back(MakeVec4(x, float(int(kind))));
        vel.push_back({0, 0, 0, 0});
        activation.push_back(e0);
        energy.push_back(0.0f);
        layer.push_back(layerId);
        dissolvedAt.push_back(-1.0f);
        id.push_back(uint32_t(id.size()));
    }
    size_t Count(ParticleKind kind) const {
        size_t n = 0;
        for (const Vec4& p : pos) n += (KindOf(p) == int(kind));
        return n;
    }
    /// Reorders by creation id (the simulation hands particles back in cell order).
    void SortById();
};

/// Non-owning structure-of-arrays view, passed by value into kernels.
struct ParticleView {
    int n;       ///< particles in the arrays (active first, dissolved last)
    Vec4* pos;   ///< x, y, z, kind
    Vec4* vel;   ///< vx, vy, vz, unused
    Vec2* rhoP;  ///< fluid: (density, p / density^2); solid: (Psi = rho0 * V_b, 0)
    Vec4* acc;   ///< fluid acceleration; w unused
    /// Solute: (phi_s, |grad phi_s|), the rock's own colour field phi = (V/N) sum_rock W at the
    /// particle (Eq. 2's volume mass over rest mass, m_vs / (rho_s V/N)) and its gradient's
    /// magnitude (1/m), recomputed whenever the solid changed.
    Vec2* solidField;
    float* energy;      ///< Eq. 3 excitation
    float* activation;  ///< E0
    int32_t* layer;
    float* dissolvedAt;
    uint32_t* id;
};

}  // namespace strata

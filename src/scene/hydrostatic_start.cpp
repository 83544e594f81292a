// The hydrostatic start: fluid kernel shares and the column compression they scale.
#include "src/scene/hydrostatic_start.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>

#include "cuda/sph_kernels.h"

namespace strata {

namespace {
/// Particles bucketed by cells of the support radius: every neighbour within h of a point lies
/// in the 27 cells around the point's own.
class HostCellIndex {
  public:
    HostCellIndex(const HostParticles& p, float h) : invH_(1.0f / h) {
        for (size_t i = 0; i < p.size(); ++i) cells_[Key(Cell(Xyz(p.pos[i])))].push_back(i);
    }
    template <class F>
    void ForEachNear(Vec3 x, F&& f) const {
        const auto [cx, cy, cz] = Cell(x);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const auto it = cells_.find(Key({cx + dx, cy + dy, cz + dz}));
                    if (it == cells_.end()) continue;
                    for (size_t j : it->second) f(j);
                }
    }

  private:
    struct Coords {
        int64_t x, y, z;
    };
    Coords Cell(Vec3 x) const {
        return {int64_t(std::floor(x.x * invH_)), int64_t(std::floor(x.y * invH_)),
                int64_t(std::floor(x.z * invH_))};
    }
    /// 21 bits per axis: cells of the local frame (|index| < 2^20) never collide.
    static int64_t Key(Coords c) {
        const int64_t m = (int64_t(1) << 21) - 1;
        return ((c.x & m) << 42) | ((c.y & m) << 21) | (c.z & m);
    }
    float invH_;
    std::unordered_map<int64_t, std::vector<size_t>> cells_;
};

/// The downward displacement int_{zBottom}^{z} (1 - rho0 / rho(z')) dz' of open water at
/// lattice height z (see CompressToHydrostaticRest), for gravity -g z, g > 0.
double OpenWaterDisplacement(const SphParams& sph, double g, double surfaceZ, double zBottom,
                             double z) {
    const double a = double(sph.restDensity) * g / double(sph.Stiffness());
    const double k = 1.0 - 1.0 / double(sph.gamma);
    // u^k - 1 = expm1(k log1p(a depth)): no cancellation when a depth << 1 (a ~ 1e-3 / m).
    auto ukMinusOne = [&](double zz) {
        return std::expm1(k * std::log1p(a * std::max(0.0, surfaceZ - zz)));
    };
    return (z - zBottom) - (ukMinusOne(zBottom) - ukMinusOne(z)) / (a * k);
}

/// The open-water strain s = 1 - rho0 / rho at lattice height z.
double OpenWaterStrain(const SphParams& sph, double g, double surfaceZ, double z) {
    const double pressure = double(sph.restDensity) * g * std::max(0.0, surfaceZ - z);
    return 1.0 - std::pow(1.0 + pressure / double(sph.Stiffness()), -1.0 / double(sph.gamma));
}

constexpr float kLeastShare = 0.25f;
}  // namespace

std::vector<float> FluidKernelShares(const HostParticles& p, const SphParams& sph,
                                     float soluteSpacing) {
    const KernelConstants k = MakeKernelConstants(sph.supportRadius);
    const double d3 = double(sph.spacing) * sph.spacing * sph.spacing;
    // Psi_b / m for each solid kind: V_b / d^3, rock's as the core weighs it.
    const double rockWeight = double(soluteSpacing) * soluteSpacing * soluteSpacing / d3;
    const HostCellIndex index(p, sph.supportRadius);
    std::vector<float> share(p.size(), 0.0f);
    for (size_t i = 0; i < p.size(); ++i) {
        if (KindOf(p.pos[i]) != int(ParticleKind::Fluid)) continue;
        const Vec3 xi = Xyz(p.pos[i]);
        double fluid = 0.0, solid = 0.0;
        index.ForEachNear(xi, [&](size_t j) {
            const float r2 = Norm2(xi - Xyz(p.pos[j]));
            const int kind = KindOf(p.pos[j]);
            if (r2 >= k.h2) return;
            const double w = CubicW(std::sqrt(r2), k);
            if (kind == int(ParticleKind::Fluid))
                fluid += w;
            else if (kind == int(ParticleKind::Solute))
                solid += rockWeight * w;
            else if (kind == int(ParticleKind::Boundary))
                solid += w;
        });
        share[i] = float(fluid / (fluid + solid));  // fluid >= W(0) > 0: the particle itself
    }
    return share;
}

void CompressToHydrostaticRest(HostParticles& p, const SphParams& sph, float surfaceZ,
                               float soluteSpacing) {
    const double g = -double(sph.gravity.z);
    if (!(g > 0.0)) return;
    const std::vector<float> share = FluidKernelShares(p, sph, soluteSpacing);
    // The fluid particles of each lattice column, keyed by their exact (x, y).
    std::map<std::pair<float, float>, std::vector<size_t>> columns;
    for (size_t i = 0; i < p.size(); ++i)
        if (KindOf(p.pos[i]) == int(ParticleKind::Fluid))
            columns[{p.pos[i].x, p.pos[i].y}].push_back(i);
    const double d = double(sph.spacing);
    for (auto& [key, members] : columns) {
        std::sort(members.begin(), members.end(),
                  [&](size_t a, size_t b) { return p.pos[a].z < p.pos[b].z; });
        // A column interrupted by something solid (water above and below a rock arch) is
        // compressed segment by segment: each keeps its own bottom face.
        double zBottom = 0.0, zPrevious = 0.0, openBelow = 0.0, moved = 0.0;
        for (size_t k = 0; k < members.size(); ++k) {
            const size_t i = members[k];
            const double z = double(p.pos[i].z);
            if (k == 0 || z - zPrevious > 1.5 * d) {
                zBottom = z - 0.5 * d;
                openBelow = moved = 0.0;
            }
            zPrevious = z;
            // This spacing's open-water squeeze, scaled up where solids hold part of the kernel.
            const double open = OpenWaterDisplacement(sph, g, surfaceZ, zBottom, z);
            const double f = std::max(share[i], kLeastShare);
            const double s = OpenWaterStrain(sph, g, surfaceZ, z);
            moved += f >= 1.0 ? open - openBelow : (open - openBelow) / (f * (1.0 - s) + s);
            openBelow = open;
            p.pos[i].z = float(z - moved);
        }
    }
}

}  // namespace strata

// Lattice sampling of boxes and box walls into particles: the building blocks of every scene.
#pragma once

#include <functional>

#include "cuda/particles.h"
#include "cuda/sph_params.h"

namespace strata {

/// Adds particles on a cubic lattice of `spacing` filling `box` (centres at lo + spacing/2 + k
/// spacing). `keep`, when given, filters the candidate positions. Returns how many were added.
size_t AddLattice(HostParticles& p, const Box& box, float spacing, ParticleKind kind,
                  int32_t layer = -1, float activation = 0.0f,
                  const std::function<bool(Vec3)>& keep = {});

/// Which faces of a tank get walls (periodic axes and an open top get none).
struct WallFaces {
    bool xLo = true, xHi = true, yLo = true, yHi = true, zLo = true, zHi = false;
};

/// Boundary particles `layers` deep outside the faces of `inner`, on the fluid lattice, so the
/// fluid at lo + spacing/2 sits half a spacing from the first wall layer.
size_t AddBoxWalls(HostParticles& p, const Box& inner, float spacing, int layers,
                   const WallFaces& faces);

/// Compresses every fluid column to the hydrostatic density of the Tait equation of state, so
/// water starts at rest in equilibrium instead of free-falling for ~2H/c0 from the rest-density
/// lattice (with p = 0) and then ringing acoustically. Under Tait, p = B ((rho/rho0)^gamma - 1)
/// with B = rho0 c0^2 / gamma (SphParams::Stiffness), so rho(p) = rho0 (1 + p/B)^(1/gamma).
/// In the lattice coordinate z (a mass coordinate: every layer holds rho0 d of water per unit
/// area) the water above weighs exactly p(z) = rho0 |g| (surfaceZ - z) (0 above the surface),
/// and a layer dz is squeezed to dz rho0 / rho(z). Each column of fluid particles with the same
/// (x, y) keeps its bottom face (lowest centre - d/2) z_b (a column broken by a gap of more
/// than a spacing, water above and below a rock arch, keeps one per segment), and each particle
/// moves down by
///   dz(z) = int_{z_b}^{z} (1 - rho0 / rho(z')) dz',
/// closed form with a = rho0 |g| / B, u(z) = 1 + a (surfaceZ - z), k = 1 - 1/gamma:
///   dz = (z - z_b) - (u(z_b)^k - u(z)^k) / (a k).
/// The SPH summation density (one particle mass) then reads rho(z) away from the free surface
/// and the walls. Every fluid particle of `p` is taken to lie under the one surface `surfaceZ`;
/// gravity is taken along -z (sph.gravity.z, any magnitude); with none, or pointing up, nothing
/// moves. Only fluid particles move, so walls and rock may be added before or after.
void CompressToHydrostaticRest(HostParticles& p, const SphParams& sph, float surfaceZ);

/// SPH parameters for fluid spacing d: h = 2d, m = rho0 d^3, c0 from the largest expected speed.
SphParams MakeSphParams(float spacing, float expectedMaxSpeed, const Box& domain);

}  // namespace strata

// Water that starts at rest under its own weight: the fluid lattice compressed to the
// hydrostatic density of the equation of state, with the solids' share of each kernel counted.
#pragma once

#include <vector>

#include "cuda/particles.h"
#include "cuda/sph_params.h"

namespace strata {

/// The fluid's share of each fluid particle's SPH density sum as the particles lie now,
///   f_i = m sum_fluid W_ij / (m sum_fluid W_ij + sum_solid Psi_b W_ib),
/// with Psi_b = rho0 V_b as the core weights solids (walls and rock-shell at the fluid spacing
/// d: V_b = d^3; erodible and fixed rock at `soluteSpacing`: V_b = d_s^3). 1 in open water and
/// at a free surface (air adds nothing), 0.85 over a flat face on the water's lattice, about
/// 0.4 in a shaft two particles wide. Indexed like `p`; non-fluid entries are 0. Periodic
/// images are not followed: beside a periodic face both sums miss the same far side.
std::vector<float> FluidKernelShares(const HostParticles& p, const SphParams& sph,
                                     float soluteSpacing);

/// Compresses every fluid column to the hydrostatic density of the Tait equation of state, so
/// water starts at rest in equilibrium instead of free-falling for ~2H/c0 from the rest-density
/// lattice (with p = 0) and then ringing acoustically. Under Tait, p = B ((rho/rho0)^gamma - 1)
/// with B = rho0 c0^2 / gamma (SphParams::Stiffness), so rho(p) = rho0 (1 + p/B)^(1/gamma).
/// In the lattice coordinate z (a mass coordinate: every layer holds rho0 d of water per unit
/// area) the water above weighs exactly p(z) = rho0 |g| (surfaceZ - z) (0 above the surface),
/// and open water is squeezed by the strain s(z) = 1 - rho0 / rho(z). Each column of fluid
/// particles with the same (x, y) keeps its bottom face (lowest centre - d/2) z_b (a column
/// broken by a gap of more than a spacing, water above and below a rock arch, keeps one per
/// segment); with no solid in reach each particle moves down by
///   dz(z) = int_{z_b}^{z} s(z') dz',
/// closed form with a = rho0 |g| / B, u(z) = 1 + a (surfaceZ - z), k = 1 - 1/gamma:
///   dz = (z - z_b) - (u(z_b)^k - u(z)^k) / (a k).
/// Solids do not move, so where they hold a share 1 - f of a particle's kernel
/// (FluidKernelShares, at the lattice) squeezing the water by eps raises the sum only by
/// f eps / (1 - eps): reaching rho(z) takes eps = s / (f (1 - s) + s). Each spacing of the
/// column is therefore squeezed by its particle's own factor 1 / (f (1 - s) + s) (f floored at
/// 1/4, so a particle alone in a crack is not driven into the rock). Without it the water of a
/// narrow shaft started well short of its weight and bounced undamped (free-slip rock, the
/// column moving as one). The SPH summation density then reads rho(z) away from the free
/// surface. Every fluid particle of `p` is taken to lie under the one surface `surfaceZ`;
/// gravity is taken along -z (sph.gravity.z, any magnitude); with none, or pointing up, nothing
/// moves. Only fluid particles move; solids must be in `p` for their share to count.
void CompressToHydrostaticRest(HostParticles& p, const SphParams& sph, float surfaceZ,
                               float soluteSpacing);

}  // namespace strata

// Per-particle work of the divergence-free SPH solver (Bender & Koschier 2015, "Divergence-free
// smoothed particle hydrodynamics"; 2017, "Divergence-free SPH for incompressible and viscous
// fluids"), written once for both compilers. Like step_functions.h, each function gathers over
// its neighbours and writes only its own particle: the result does not depend on scheduling.
//
// Notation: m the fluid particle mass, Psi_b = rho0 V_b the Akinci boundary weight, W the cubic
// spline. A pressure solve finds per-particle k_i = p_i / rho_i^2 so that the velocity change
//   dv_i = -dt [ sum_f m (k_i + k_f) gradW_if + sum_b Psi_b k_i gradW_ib ]          (B&K Eq. 9)
// removes the predicted compression of particle i, taking only k_i as unknown (a Jacobi step):
//   k_i = (compression) / (dt^2 a_i),  a_i = |sum_f m gradW + sum_b Psi gradW|^2
//                                            + sum_f |m gradW|^2                 (B&K Eq. 8)
// Static boundaries do not move (v_b = 0) and take no pressure of their own, which is the term
// the denominator a_i carries for them (Akinci et al. 2012 as in SPlisHSPlasH's DFSPH).
#pragma once

#include "neighbour_grid.h"
#include "particles.h"
#include "sph_params.h"
#include "step_functions.h"

namespace strata {

/// A fluid particle with fewer neighbours than this is at the free surface: the divergence
/// solve leaves it alone (its kernel sum is truncated; correcting it would pull the surface in).
/// A full neighbourhood within h = 2 d holds about 4/3 pi 2^3 = 33 particles.
constexpr int kDfsphMinNeighbours = 20;

/// The share of last step's k sum a solve starts from, where the particle is compressed again
/// (B&K 2017's warm start as SPlisHSPlasH applies it; the full sum overshoots: the solve cannot
/// take pressure back, as water cannot pull).
constexpr float kDfsphWarmStart = 0.5f;

/// Density rho_i = sum_f m W + sum_b Psi_b W and the inverse 1 / a_i of the solve's diagonal
/// (0 for a particle without neighbours). rhoP.y is unused by DFSPH (the pressures live in
/// the k sums, see DfsphCorrectVelocityAt).
STRATA_HD inline void DfsphFactorAt(int i, const ParticleView& p, const GridView& g,
                                    const StepConstants& c, float* invDiagonal) {
    if (KindOf(p.pos[i]) != int(ParticleKind::Fluid)) return;
    float rhoFluid = 0.0f, rhoSolid = 0.0f, sumSquares = 0.0f;
    Vec3 sumGrad{0.0f, 0.0f, 0.0f};
    // The density includes the particle itself, summed in cell order like DensityAt's.
    ForEachInSupport(i, p, g, c, [&](uint32_t j, int kj, Vec3 rij, float r2) {
        const float r = sqrtf(r2);
        const float w = CubicW(r, c.kernel);
        if (kj == int(ParticleKind::Fluid)) {
            rhoFluid += w;
            if (j == uint32_t(i)) return;
            const Vec3 gw = c.mass * CubicGradW(rij, r, c.kernel);
            sumGrad += gw;
            sumSquares += Norm2(gw);
        } else {
            const float psi = p.rhoP[j].x;
            rhoSolid += psi * w;
            sumGrad += psi * CubicGradW(rij, r, c.kernel);
        }
    });
    const float diagonal = Norm2(sumGrad) + sumSquares;
    invDiagonal[i] = diagonal > 1e-9f * c.mass * c.mass * c.kernel.h2 ? 1.0f / diagonal : 0.0f;
    p.rhoP[i] = {c.mass * rhoFluid + rhoSolid, 0.0f};
}

/// The density rate D rho_i / Dt = sum_f m (v_i - v_f).gradW + sum_b Psi v_i.gradW
/// (positive: compressing) of particle i at the current velocities.
STRATA_HD inline float CompressionRateAt(int i, const ParticleView& p, const GridView& g,
                                         const StepConstants& c, int* neighbours) {
    const Vec3 vi = Xyz(p.vel[i]);
    float rate = 0.0f;
    int count = 0;
    ForEachNeighbourInSupport(i, p, g, c, [&](uint32_t j, int kj, Vec3 rij, float r2) {
        ++count;
        const Vec3 gw = CubicGradW(rij, sqrtf(r2), c.kernel);
        if (kj == int(ParticleKind::Fluid))
            rate += c.mass * Dot(vi - Xyz(p.vel[j]), gw);
        else
            rate += p.rhoP[j].x * Dot(vi, gw);
    });
    *neighbours = count;
    return rate;
}

/// One solve iteration's prediction for fluid particle i: the compression to remove and its k_i.
/// Density solve: rho*_i = rho_i + dt rate, k = max(rho* - rho0, 0) / (dt^2 a).
/// Divergence solve: k = max(rate, 0) / (dt a), 0 at the free surface (too few neighbours).
/// Only compression is corrected: water cannot pull. `residual` gets the compression as a
/// fraction of rho0 over one step (what the tolerances bound); non-fluid particles get
/// k = residual = 0.
STRATA_HD inline void DfsphPredictAt(int i, const ParticleView& p, const GridView& g,
                                     const StepConstants& c, const float* invDiagonal, float dt,
                                     bool divergence, float* k, double* residual) {
    if (KindOf(p.pos[i]) != int(ParticleKind::Fluid)) {
        k[i] = 0.0f;
        residual[i] = 0.0;
        return;
    }
    int neighbours = 0;
    const float rate = CompressionRateAt(i, p, g, c, &neighbours);
    if (divergence) {
        const float comp = rate > 0.0f && neighbours >= kDfsphMinNeighbours ? rate : 0.0f;
        k[i] = comp * invDiagonal[i] / dt;
        residual[i] = double(comp * dt / c.rho0);
    } else {
        const float excess = p.rhoP[i].x + dt * rate - c.rho0;
        const float comp = excess > 0.0f ? excess : 0.0f;
        k[i] = comp * invDiagonal[i] / (dt * dt);
        residual[i] = double(comp / c.rho0);
    }
}

/// k_i of a warm start, given the first prediction's k: a share of last step's sum (component
/// 0: density solve, 1: divergence solve) where the particle is compressed, else 0; the sum
/// restarts from it.
STRATA_HD inline void DfsphWarmStartAt(int i, Vec2* kSum, int component, float* k) {
    float& sum = component == 0 ? kSum[i].x : kSum[i].y;
    const float warm = k[i] > 0.0f && sum > 0.0f ? kDfsphWarmStart * sum : 0.0f;
    k[i] = warm;
    sum = warm;
}

/// Applies one iteration's pressure to fluid particle i's velocity (B&K Eq. 9) and, unless
/// `component` is -1, adds k_i to that component of the particle's k sum. The sums travel with
/// the particles from step to step: the next step's solves start from them (B&K 2017's warm
/// start), and the two sums together are the pressure over the step, p_i = rho_i^2 (sum k) as
/// for WCSPH (a field only as a mean over steps: the Jacobi sums alternate step to step).
STRATA_HD inline void DfsphCorrectVelocityAt(int i, const ParticleView& p, const GridView& g,
                                             const StepConstants& c, const float* k, float dt,
                                             Vec2* kSum, int component) {
    const Vec4 xi4 = p.pos[i];
    if (KindOf(xi4) != int(ParticleKind::Fluid)) return;
    const float ki = k[i];
    Vec3 dv{0.0f, 0.0f, 0.0f};
    ForEachNeighbourInSupport(i, p, g, c, [&](uint32_t j, int kj, Vec3 rij, float r2) {
        const Vec3 gw = CubicGradW(rij, sqrtf(r2), c.kernel);
        const float coef = kj == int(ParticleKind::Fluid) ? c.mass * (ki + k[j]) : p.rhoP[j].x * ki;
        dv += (-dt * coef) * gw;
    });
    p.vel[i] = MakeVec4(Xyz(p.vel[i]) + dv, 0.0f);
    if (component == 0) kSum[i].x += ki;
    if (component == 1) kSum[i].y += ki;
}

}  // namespace strata

// Parameters of the dissolution models: the collision-energy model of Jiang, Southern & Zhang
// (Sec. 3.2-3.3, `paper`) and strata's surface-rate form of it (`surface`, the default).
#pragma once

#include "sph_kernels.h"

namespace strata {

/// How a rock particle's excitation turns into dissolution.
enum class DissolutionModel {
    /// Collision theory's rate law on the rock's wetted surface: the face recedes at
    ///   w = Z exp(-E0 / e),  e = 1/2 |u_f|^2 (+ 1/2 eps^2),
    /// u_f the kernel-filtered water velocity at the rock particle (relative to the rock), E0
    /// the layer's activation energy (J/kg = m^2/s^2) and Z the rate constant (m/s): the
    /// Arrhenius form k = Z exp(-E_a / kT) with the water's local kinetic energy in the place of
    /// kT. Each particle carries a dissolved fraction xi, dxi/dt = 2 |grad c_f| w, where c_f is
    /// the SPH colour field of the water: by the coarea formula the rock side of a face holds
    /// half of the integral of |grad c_f| across it, so sum_s V_s dxi_s/dt = w * (wetted area)
    /// at any fluid or solute spacing. A particle leaves the solid at xi = 1. The dissolution
    /// time of a body follows as T = exp(E0 / e) V^(1/3) / (Z S): the paper's Eq. 7.
    Surface,
    /// The paper's Eq. 2-4 as written (normalisations in step_functions.h): E_s accumulates the
    /// kernel-weighted kinetic energy of water moving towards the particle (m^2/s) and the
    /// particle dissolves once E_s >= E0. Its rate depends on the spacing (README).
    Paper,
};

/// Normalisation choices of the `paper` model (Jiang, Southern & Zhang's Eq. 2-4 as written):
/// - Eq. 2 volume mass is used as the dimensionless ratio m_vs / (rho_s V/N): 1 inside the
///   solid, about 1/2 on a flat face, so the excitation is an energy per unit solute volume and
///   a particle's share does not depend on how finely the solute is sampled.
/// - Eq. 3 accumulates a rate times dt: E_s += dt * 1/2 * phi_s * sum_f V_f (v_l + eps)^2
///   W_poly6, i.e. E_s is the time integral of the SPH-interpolated specific kinetic energy of
///   impinging water (unit m^2/s). The paper's (m_f/rho_f)^2 would make E depend on the fluid
///   particle volume; the single V_f keeps the sum an SPH interpolant of v_l^2.
/// - Eq. 4 uses the unit direction (x_s - x_f)/|x_s - x_f|, so v_l is a velocity (m/s).
/// - Eq. 3-4 split a rotating body's motion as the paper does: Eq. 4's v_s is its linear
///   velocity, Eq. 3 adds v_w = w x r (r to the body's centre) to v_l's vector (DissolvePaperAt).
/// `surface` measures the water against the solid's own velocity, v + w x r for a rigid body's
/// particles and 0 for static rock (SolidVelocityAt, cuda/step_functions.h).
struct DissolutionParams {
    bool enabled = true;
    DissolutionModel model = DissolutionModel::Surface;
    float soluteSpacing = 0.1f;  ///< lattice spacing of the solute (V/N = spacing^3)
    float epsilon = 1e-5f;       ///< thermal term (m/s), paper's value
    float rate = 0.1f;           ///< `surface`: Z, the recession speed at E0 = 0 (m/s)
    /// `surface`: the kernel over which the water's velocity at a face is averaged when it
    /// reaches further than the SPH kernel (h = 0: the SPH kernel itself).
    KernelConstants faceFilter{};
};

/// Whether the surface model's face filter reaches beyond the SPH kernel of radius h: the
/// engine then keeps per-cell water sums for its far cells (CellFlowAt).
STRATA_HD inline bool FaceFilterBeyondKernel(const DissolutionParams& d, float h) {
    return d.enabled && d.model == DissolutionModel::Surface && d.faceFilter.h > h;
}

}  // namespace strata

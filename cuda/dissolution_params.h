// Parameters of the collision-energy dissolution model (Jiang, Southern & Zhang, Sec. 3.2-3.3).
#pragma once

namespace strata {

/// Normalisation choices (see ../shared paper NOTES and dissolution.h):
/// - Eq. 2 volume mass is used as the dimensionless ratio m_vs / (rho_s V/N): 1 inside the
///   solid, about 1/2 on a flat face, so the excitation is an energy per unit solute volume and
///   a particle's share does not depend on how finely the solute is sampled.
/// - Eq. 3 accumulates a rate times dt: E_s += dt * 1/2 * phi_s * sum_f V_f (v_l + v_w + eps)^2
///   W_poly6, i.e. E_s is the time integral of the SPH-interpolated specific kinetic energy of
///   impinging water (unit m^2/s). The paper's (m_f/rho_f)^2 would make E depend on the fluid
///   particle volume; the single V_f keeps the sum an SPH interpolant of v_l^2.
/// - Eq. 4 uses the unit direction (x_s - x_f)/|x_s - x_f|, so v_l is a velocity (m/s).
struct DissolutionParams {
    bool enabled = true;
    float soluteSpacing = 0.1f;   ///< lattice spacing of the solute (V/N = spacing^3)
    float epsilon = 1e-5f;        ///< thermal term (m/s), paper's value
    bool rotatingBodies = false;  ///< v_w = w x r only when a body rotates (none yet)
};

}  // namespace strata

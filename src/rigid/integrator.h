// One semi-implicit step of a rigid body: symplectic Euler with a symplectic free rotation.
#pragma once

#include "src/rigid/rigid_body.h"
#include "src/rigid/wrench.h"

namespace strata {

/// Advances `body` by dt under the wrench `w`, evaluated at the state before the step.
///
/// Symplectic Euler (kick, then drift with the new momenta): P += dt F, L += dt tau (world
/// frame), c += dt P / M, then the orientation follows the torque-free motion with the new L
/// for dt. That rotation is the splitting of Dullweber, Leimkuhler & McLachlan (J. Chem. Phys.
/// 107, 5840, 1997; Touma & Wisdom 1994): the kinetic energy sum_k Pi_k^2 / (2 I_k) of the body
/// angular momentum Pi = R^T L splits into three terms, each the exact rotation about one
/// principal axis by dt Pi_k / I_k, composed as x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2). Each
/// part rotates R and leaves the world L alone, so L is kept to rounding and the energy error
/// stays bounded (second order, no drift). Measured on a body of moments 1 : 2 : 3 spinning at
/// 5 rad/s near its middle axis: the plain explicit update, R advanced by omega = I_world^-1 L
/// at the start of the step, gained 58 % energy in 100 s at |omega| dt = 0.005; omega taken at
/// the half-step orientation still drifted, 0.45 % in 1000 s at |omega| dt = 0.05; the
/// splitting stayed within 1.7e-5 there.
void StepRigidBody(RigidBody& body, const Wrench& w, double dt);

/// Only the torque-free rotation of StepRigidBody for dt (L unchanged).
void RotateFree(RigidBody& body, double dt);

}  // namespace strata

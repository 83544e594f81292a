// Symplectic Euler kick-drift; the free rotation by the principal-axis splitting.
#include "src/rigid/integrator.h"

namespace strata {
namespace {

/// The exact flow of the kinetic energy term Pi_k^2 / (2 I_k) for time h: a rotation of the body
/// about its principal axis k by h Pi_k / I_k (Pi_k is constant along it).
void RotateAboutPrincipalAxis(RigidBody& body, int k, double h) {
    const Eigen::Vector3d pi = body.orientation.conjugate() * body.angularMomentum;
    const double angle = h * pi[k] / body.principalMoments()[k];
    body.orientation =
        body.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(k)));
}

}  // namespace

void RotateFree(RigidBody& body, double dt) {
    RotateAboutPrincipalAxis(body, 0, 0.5 * dt);
    RotateAboutPrincipalAxis(body, 1, 0.5 * dt);
    RotateAboutPrincipalAxis(body, 2, dt);
    RotateAboutPrincipalAxis(body, 1, 0.5 * dt);
    RotateAboutPrincipalAxis(body, 0, 0.5 * dt);
    body.orientation.normalize();
}

void StepRigidBody(RigidBody& body, const Wrench& w, double dt) {
    body.momentum += dt * w.force;
    body.angularMomentum += dt * w.torque;
    body.centre += dt * body.Velocity();
    RotateFree(body, dt);
}

}  // namespace strata

// Particle-based penalty contact of a rigid body with the ground: a spring-damper on each
// particle's penetration along the surface normal, and Coulomb friction with a tangential
// spring (Cundall & Strack 1979), so a body below its friction angle sticks instead of creeping.
#pragma once

#include <vector>

#include "src/rigid/contact_surface.h"
#include "src/rigid/rigid_body.h"
#include "src/rigid/wrench.h"

namespace strata {

/// Per particle: normal stiffness k (N/m), tangential stiffness k_t (N/m), damping c (N s/m,
/// along the normal and the tangent) and the friction coefficient mu.
struct ContactParams {
    double stiffness = 0.0;
    double tangentialStiffness = 0.0;
    double damping = 0.0;
    double friction = 0.6;
};

/// Contact for `body` landing at up to `impactSpeed` (m/s) under gravity of magnitude `gravity`
/// (m/s^2). With n the particles across the body (its diameter / d + 1), m its particle mass
/// and M its mass:
///   k = max(20 g n m / d, M (4 v / d)^2)
/// so a column of n particles resting on its lowest one sinks d / 20, and the body landing at v
/// on a single particle stops within d / 4 (v sqrt(m_eff / k), the effective mass of a point
/// contact m_eff = (1 / M + (r x n)^T I^-1 (r x n))^-1 at most M: a corner below the centre).
/// Sized for an edge of n particles instead, (M / n) (4 v / d)^2, a block tumbling onto its
/// corner sank 0.25, 0.38, 0.46 and 0.52 d at n = 9, 16, 24 and 31 (rigid-fall at 6, 12, 18 and
/// 24 particles along it): a corner carries the impact, not n particles. c = 2 sqrt(k m),
/// a single particle on its spring critically damped; k_t = 2/7 k, the usual discrete-element
/// ratio that gives a sphere the same period in both directions (Schaefer, Dippel & Wolf 1996).
ContactParams DesignContact(const RigidBody& body, double impactSpeed, double gravity,
                            double friction);

/// The step rule of StepRigidBody with these contacts (s). Linearised, the contacts of a body
/// give a stiffness K = sum_i (k J_i^T J_i + k_t T_i^T T_i) over its touching particles (J_i,
/// T_i: the body's velocity to the normal and tangential velocity of contact i) and a damping
/// C = c sum_i G_i^T G_i (G_i: to the full point velocity). With M the body's mass matrix,
/// sum_i m [r_i]x^T [r_i]x <= I bounds the traces, however many particles touch and whatever
/// the normals: trace(M^-1 K) <= (4 k + 2 k_t) / m and trace(M^-1 C) <= 6 c / m, so
///   omega_max = sqrt((4 k + 2 k_t) / m), gamma_max = 6 c / m, zeta = gamma_max / (2 omega_max).
/// Symplectic Euler on x'' = -omega^2 x - 2 zeta omega x' is stable for
/// omega dt < 2 (sqrt(zeta^2 + 1) - zeta); the rule takes half of that at omega_max.
double StableContactStep(const ContactParams& c, double particleMass);

/// The tangential spring of each particle of a body (m; zero while it does not touch).
struct ContactState {
    std::vector<Eigen::Vector3d> shear;
};

/// What the contact saw at one evaluation.
struct ContactReport {
    int touching = 0;             ///< particles in contact
    double maxPenetration = 0.0;  ///< deepest particle face below the surface (m)
    /// The patch the ground pushes on, weighted by each point's normal force fn (points p
    /// relative to the body's centre): sum fn, sum fn n, sum fn p and sum fn |p|^2.
    double normalForce = 0.0;
    Eigen::Vector3d normalSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d momentSum = Eigen::Vector3d::Zero();
    double spreadSum = 0.0;
};

/// The contact wrench on `body` at its current state, and the tangential springs advanced over
/// the step dt about to be taken. Each particle is a cube of side d; it penetrates the ground
/// by delta along n (ContactSurface::Touch: on a heightfield, its face d / 2 below its centre
/// against the tangent plane), and where delta > 0 the ground pushes at p = x - (d / 2) n with
///   f_n = max(0, k delta - c v_n),  f_t = -k_t xi - c v_t, capped at |f_t| <= mu f_n,
/// v_n, v_t the normal and tangential parts of the body's velocity at p and xi the particle's
/// tangential spring: kept in the tangent plane, stretched by v_t dt, and where friction slips
/// set to the stretch the cap allows (Luding 2008); released when the particle lets go.
/// Throws strata::Error unless `state` has one spring per particle.
Wrench ContactWrench(const RigidBody& body, const ContactSurface& ground, const ContactParams& c,
                     ContactState& state, double dt, ContactReport* report = nullptr);

}  // namespace strata

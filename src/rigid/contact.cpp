// Penalty contact: design, step rule and the wrench with its tangential springs.
#include "src/rigid/contact.h"

#include <algorithm>
#include <cmath>

#include "src/common/error.h"

namespace strata {

ContactParams DesignContact(const RigidBody& body, double impactSpeed, double gravity,
                            double friction) {
    const double d = body.spacing(), m = body.particleMass();
    const double across = 2.0 * body.radius() / d + 1.0;
    const double landing = 4.0 * impactSpeed / d;
    ContactParams c;
    c.stiffness = std::max(20.0 * gravity * across * m / d, body.mass() * landing * landing);
    c.tangentialStiffness = 2.0 / 7.0 * c.stiffness;
    c.damping = 2.0 * std::sqrt(c.stiffness * m);
    c.friction = friction;
    return c;
}

double StableContactStep(const ContactParams& c, double particleMass) {
    const double omega =
        std::sqrt((4.0 * c.stiffness + 2.0 * c.tangentialStiffness) / particleMass);
    const double zeta = 6.0 * c.damping / particleMass / (2.0 * omega);
    return 0.5 * 2.0 * (std::sqrt(zeta * zeta + 1.0) - zeta) / omega;
}

Wrench ContactWrench(const RigidBody& body, const ContactSurface& ground, const ContactParams& c,
                     ContactState& state, double dt, ContactReport* report) {
    if (state.shear.size() != body.size())
        throw Error("rigid contact", "one tangential spring per particle expected");
    const double half = 0.5 * body.spacing();
    const Eigen::Vector3d v = body.Velocity(), omega = body.AngularVelocity();
    ContactReport r;
    Wrench w;
    // Interior particles lie a spacing inside the surface: they never touch (every penetration
    // stays below d / 2, and their springs stay zero).
    for (const uint32_t i : body.surfaceParticles()) {
        Eigen::Vector3d& xi = state.shear[i];
        const Eigen::Vector3d x = body.ParticlePosition(i);
        const GroundContact touch = ground.Touch(x, half);
        const Eigen::Vector3d& n = touch.normal;
        const double delta = touch.penetration;
        if (!(delta > 0.0)) {
            xi.setZero();
            continue;
        }
        const Eigen::Vector3d p = x - half * n;
        const Eigen::Vector3d vp = v + omega.cross(p - body.centre);
        const double vn = vp.dot(n);
        const double fn = c.stiffness * delta - c.damping * vn;
        ++r.touching;
        r.maxPenetration = std::max(r.maxPenetration, delta);
        if (!(fn > 0.0)) {
            xi.setZero();
            continue;
        }
        const Eigen::Vector3d vt = vp - vn * n;
        xi -= xi.dot(n) * n;
        Eigen::Vector3d ft = -c.tangentialStiffness * xi - c.damping * vt;
        const double limit = c.friction * fn, trial = ft.norm();
        if (trial > limit) {
            ft *= limit / trial;
            xi = -(ft + c.damping * vt) / c.tangentialStiffness;
        }
        xi += dt * vt;
        const Eigen::Vector3d f = fn * n + ft;
        const Eigen::Vector3d arm = p - body.centre;
        w.force += f;
        w.torque += arm.cross(f);
        r.normalForce += fn;
        r.normalSum += fn * n;
        r.momentSum += fn * arm;
        r.spreadSum += fn * arm.squaredNorm();
    }
    if (report) *report = r;
    return w;
}

}  // namespace strata

// RigidWorld: sub-stepping each body within its contact step rule and a motion limit.
#include "src/rigid/rigid_world.h"

#include <algorithm>

#include "src/common/error.h"

namespace strata {

RigidWorld::RigidWorld(std::unique_ptr<ContactSurface> ground, const Eigen::Vector3d& gravity)
    : ground_(std::move(ground)), gravity_(gravity) {
    if (!ground_) throw Error("rigid world", "no ground");
}

void RigidWorld::SetGround(std::unique_ptr<ContactSurface> ground) {
    if (!ground) throw Error("rigid world", "no ground");
    ground_ = std::move(ground);
}

size_t RigidWorld::Add(RigidBody body, const ContactParams& contact) {
    const double step = StableContactStep(contact, body.particleMass());
    ContactState state{std::vector<Eigen::Vector3d>(body.size(), Eigen::Vector3d::Zero())};
    bodies_.push_back({std::move(body), contact, step, std::move(state), {}, 0.0});
    return bodies_.size() - 1;
}

void RigidWorld::Advance(double dt, const std::vector<Wrench>& external) {
    if (!external.empty() && external.size() != bodies_.size())
        throw Error("rigid world", "one external wrench per body, or none");
    // Bodies do not touch each other: each is advanced whole by one thread, so the result does
    // not depend on the thread count.
    long substeps = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : substeps) if (bodies_.size() > 1)
    for (size_t b = 0; b < bodies_.size(); ++b) {
        Entry& e = bodies_[b];
        for (double done = 0.0; done < dt;) {
            // No particle moves more than d / 10: the contact sees every penetration grow.
            const double speed =
                e.body.Velocity().norm() + e.body.AngularVelocity().norm() * e.body.radius();
            double h = e.stableStep;
            if (speed > 0.0) h = std::min(h, 0.1 * e.body.spacing() / speed);
            h = std::min(h, dt - done);
            if (dt - done - h < 1e-9 * dt) h = dt - done;  // no sliver of a last sub-step
            Wrench w = GravityWrench(e.body, gravity_);
            w += ContactWrench(e.body, *ground_, e.contact, e.state, h, &e.report);
            e.deepest = std::max(e.deepest, e.report.maxPenetration);
            if (!external.empty()) w += external[b];
            StepRigidBody(e.body, w, h);
            done += h;
            ++substeps;
        }
    }
    substeps_ += substeps;
}

}  // namespace strata

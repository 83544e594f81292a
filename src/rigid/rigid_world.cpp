// RigidWorld: sub-stepping each body within its contact step rule and a motion limit.
#include "src/rigid/rigid_world.h"

#include <algorithm>
#include <cmath>

#include "src/common/error.h"
#include "src/rigid/body_contact.h"
#include "src/rigid/body_islands.h"

namespace strata {

namespace {
/// An upper bound of the speed of any point of the body: |v| + |omega| r.
double FastestPointSpeed(const RigidBody& body) {
    return body.Velocity().norm() + body.AngularVelocity().norm() * body.radius();
}
}  // namespace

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

void RigidWorld::Reshape(size_t b, const std::vector<uint8_t>& keep) {
    Entry& e = bodies_.at(b);
    if (keep.size() != e.body.size())
        throw Error("rigid world", "one keep flag per particle of the body expected");
    if (std::none_of(keep.begin(), keep.end(), [](uint8_t k) { return k != 0; })) {
        e.retired = true;
        return;
    }
    std::vector<Eigen::Vector3d> springs;
    for (size_t i = 0; i < keep.size(); ++i)
        if (keep[i]) springs.push_back(e.state.shear[i]);
    e.body = e.body.Without(keep);
    e.state.shear = std::move(springs);
}

double RigidWorld::SubStep(const Entry& e) const {
    // No particle moves more than d / 10: the contact sees every penetration grow.
    const double speed = FastestPointSpeed(e.body);
    double h = e.stableStep;
    if (speed > 0.0) h = std::min(h, 0.1 * e.body.spacing() / speed);
    return h;
}

Wrench RigidWorld::OwnWrench(size_t b, double h, const std::vector<Wrench>& external) {
    Entry& e = bodies_[b];
    Wrench w = GravityWrench(e.body, gravity_);
    w += ContactWrench(e.body, *ground_, e.contact, e.state, h, &e.report);
    e.deepest = std::max(e.deepest, e.report.maxPenetration);
    if (!external.empty()) w += external[b];
    return w;
}

std::vector<std::vector<size_t>> RigidWorld::Islands(double dt) const {
    // Within a step a body's particles stay within its radius plus what it can move in dt.
    std::vector<BodySphere> spheres(bodies_.size());
    for (size_t b = 0; b < bodies_.size(); ++b) {
        const RigidBody& body = bodies_[b].body;
        spheres[b] = {body.centre, bodies_[b].retired ? -1.0
                                                      : body.radius() + 0.5 * body.spacing() +
                                                            FastestPointSpeed(body) * dt};
    }
    return BodyIslands(spheres);
}

long RigidWorld::AdvanceIsland(const std::vector<size_t>& island, double dt,
                               const std::vector<Wrench>& external) {
    long substeps = 0;
    std::vector<Wrench> w(island.size());
    for (double done = 0.0; done < dt;) {
        double h = INFINITY;
        for (const size_t b : island) h = std::min(h, SubStep(bodies_[b]));
        if (island.size() > 1) h *= 0.5;
        h = std::min(h, dt - done);
        if (dt - done - h < 1e-9 * dt) h = dt - done;  // no sliver of a last sub-step
        for (size_t k = 0; k < island.size(); ++k) w[k] = OwnWrench(island[k], h, external);
        for (size_t k = 0; k < island.size(); ++k)
            for (size_t l = k + 1; l < island.size(); ++l) {
                Entry& a = bodies_[island[k]];
                Entry& b = bodies_[island[l]];
                const PairWrench pair =
                    BodyPairWrench(a.body, b.body,
                                   PairContact(a.contact, a.body.particleMass(), b.contact,
                                               b.body.particleMass()));
                w[k] += pair.onA;
                w[l] += pair.onB;
                a.deepestOverlap = std::max(a.deepestOverlap, pair.maxPenetration);
                b.deepestOverlap = std::max(b.deepestOverlap, pair.maxPenetration);
            }
        for (size_t k = 0; k < island.size(); ++k) StepRigidBody(bodies_[island[k]].body, w[k], h);
        done += h;
        ++substeps;
    }
    return substeps;
}

void RigidWorld::Advance(double dt, const std::vector<Wrench>& external) {
    if (!external.empty() && external.size() != bodies_.size())
        throw Error("rigid world", "one external wrench per body, or none");
    // Each island is advanced whole by one thread, so the result does not depend on the thread
    // count.
    const std::vector<std::vector<size_t>> islands = Islands(dt);
    long substeps = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : substeps) if (islands.size() > 1)
    for (size_t k = 0; k < islands.size(); ++k) substeps += AdvanceIsland(islands[k], dt, external);
    substeps_ += substeps;
}

}  // namespace strata

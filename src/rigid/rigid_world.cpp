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
    for (Entry& e : bodies_) Wake(e);
}

void RigidWorld::SetSleep(const SleepRule& rule) {
    if (!(rule.speed > 0.0 && rule.time > 0.0 && rule.wake > 0.0))
        throw Error("rigid world", "a sleep rule needs a positive speed, time and wake fraction");
    sleep_ = rule;
    sleeping_ = true;
}

void RigidWorld::Wake(Entry& e) {
    e.still = 0.0;
    if (!e.asleep) return;
    e.asleep = false;
    ++wakes_;
}

void RigidWorld::WakeNear(const std::vector<Eigen::Vector3d>& points, double reach) {
    for (Entry& e : bodies_) {
        if (!e.asleep) continue;
        const double r = e.body.radius() + 0.5 * e.body.spacing() + reach;
        for (const Eigen::Vector3d& x : points)
            if ((x - e.body.centre).squaredNorm() < r * r) {
                Wake(e);
                break;
            }
    }
}

bool RigidWorld::Holds(const Entry& e, const Wrench& w) const {
    const double weight = e.body.mass() * gravity_.norm();
    const Entry::Patch& s = e.patch;
    if (!s.valid) {
        const double limit = sleep_.wake * weight;
        return (w.force - e.held.force).norm() <= limit &&
               (w.torque - e.held.torque).norm() <= limit * e.body.radius();
    }
    // The reaction R and the torque T about the centre the ground must supply.
    const Eigen::Vector3d reaction = -(e.body.mass() * gravity_ + w.force);
    const Eigen::Vector3d torque = -w.torque;
    const double rn = reaction.dot(s.normal);
    if (!(rn > 0.0)) return false;  // pulled off the ground
    const double mu = 0.5 * e.contact.friction;
    if ((reaction - rn * s.normal).norm() > mu * rn) return false;  // it would slide
    // Where R must act: p x R = T, p = (R x T) / |R|^2 + lambda R, on the patch's plane.
    const double r2 = reaction.squaredNorm();
    const Eigen::Vector3d p0 = reaction.cross(torque) / r2;
    const Eigen::Vector3d p = p0 + ((s.centre - p0).dot(s.normal) / rn) * reaction;
    if ((p - s.centre).norm() > s.radius) return false;  // it would tip
    const double twist = torque.dot(reaction) / std::sqrt(r2);
    return std::fabs(twist) <= mu * rn * s.radius;  // else it would turn on the spot
}

void RigidWorld::WakeByLoad(const std::vector<Wrench>& external) {
    for (size_t b = 0; b < bodies_.size(); ++b) {
        Entry& e = bodies_[b];
        if (e.asleep && !Holds(e, external.empty() ? Wrench{} : external[b])) Wake(e);
    }
}

long RigidWorld::UpdateSleep(const std::vector<size_t>& island, double dt,
                             const std::vector<Wrench>& external) {
    bool all = true;
    for (const size_t b : island) {
        Entry& e = bodies_[b];
        // Resting on the ground, or among bodies that may touch it.
        const bool touching = e.report.touching > 0 || island.size() > 1;
        const bool slow = FastestPointSpeed(e.body) < sleep_.speed;
        e.still = slow && touching ? e.still + dt : 0.0;
        all = all && e.still >= sleep_.time;
    }
    if (!all) return 0;
    for (const size_t b : island) {
        Entry& e = bodies_[b];
        e.body.SetVelocity(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
        e.held = external.empty() ? Wrench{} : external[b];
        const ContactReport& r = e.report;
        Entry::Patch& s = e.patch;
        s.valid = island.size() == 1 && r.normalForce > 0.0;
        if (s.valid) {
            s.centre = r.momentSum / r.normalForce;
            s.normal = r.normalSum.normalized();
            s.radius =
                std::sqrt(std::max(r.spreadSum / r.normalForce - s.centre.squaredNorm(), 0.0));
        }
        e.asleep = true;
    }
    return long(island.size());
}

size_t RigidWorld::Add(RigidBody body, const ContactParams& contact) {
    const double step = StableContactStep(contact, body.particleMass());
    ContactState state{std::vector<Eigen::Vector3d>(body.size(), Eigen::Vector3d::Zero())};
    Entry e{std::move(body), contact, step, std::move(state), {}};
    bodies_.push_back(std::move(e));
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
    Wake(e);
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
    if (sleeping_) WakeByLoad(external);  // before the islands: a woken body may move
    const std::vector<std::vector<size_t>> islands = Islands(dt);
    // An island sleeps whole: a moving body that may reach a sleeping one wakes it.
    std::vector<uint8_t> moves(islands.size(), 1);
    for (size_t k = 0; k < islands.size(); ++k) {
        bool awake = false;
        for (const size_t b : islands[k]) awake = awake || !bodies_[b].asleep;
        moves[k] = awake;
        if (awake)
            for (const size_t b : islands[k])
                if (bodies_[b].asleep) Wake(bodies_[b]);
    }
    long substeps = 0, sleeps = 0;
#pragma omp parallel for schedule(dynamic) reduction(+ : substeps, sleeps) if (islands.size() > 1)
    for (size_t k = 0; k < islands.size(); ++k) {
        if (!moves[k]) continue;
        substeps += AdvanceIsland(islands[k], dt, external);
        if (sleeping_) sleeps += UpdateSleep(islands[k], dt, external);
    }
    substeps_ += substeps;
    sleeps_ += sleeps;
}

}  // namespace strata

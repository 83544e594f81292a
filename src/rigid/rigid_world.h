// RigidWorld: rigid bodies under gravity on one ground, advanced by a step loop.
#pragma once

#include <memory>
#include <vector>

#include "src/rigid/contact.h"
#include "src/rigid/integrator.h"

namespace strata {

/// Bodies under gravity resting on (or falling onto) a ground and on each other
/// (BodyPairWrench). Each body is sub-stepped on its own: within its StableContactStep, and so
/// that no particle moves more than a tenth of a spacing in one sub-step. Bodies that may touch
/// within a step (bounding spheres closer than their reach in that step) are advanced together
/// as one island, at the smallest sub-step of its members, halved (a particle can press on a
/// particle of another body and on the ground at once); the rest alone, so a body far from the
/// others costs what it did without them.
/// When a body resting on something may sleep (RigidWorld::SetSleep): its fastest point
/// slower than `speed` (m/s) for `time` (s) while it touches the ground or another body. A
/// sleeping body keeps its pose at zero velocity and costs no sub-step. It wakes when the
/// ground it rests on could no longer hold it under the external wrench of the step (the
/// water's), with a margin of 2: the reaction it needs, -(m g + F), pushing into the patch it
/// fell asleep on (the ground's contact points, weighted by their normal forces) within half
/// the friction cone, applied within the patch's RMS radius of its centre of pressure, with a
/// twist within half of what friction at that radius resists. Resting on another body (no
/// ground patch), it wakes when the wrench differs from the one it fell asleep under by
/// `wake` of its weight (torque: times its radius). It wakes too when a moving body may reach
/// it, when the ground changes within its reach (WakeNear), or when it is reshaped.
struct SleepRule {
    double speed = 0.0;
    double time = 0.0;
    double wake = 0.0;
};

class RigidWorld {
  public:
    RigidWorld(std::unique_ptr<ContactSurface> ground, const Eigen::Vector3d& gravity);

    /// Adds a body with its contact parameters; returns its index.
    size_t Add(RigidBody body, const ContactParams& contact);
    size_t size() const { return bodies_.size(); }
    const RigidBody& body(size_t b) const { return bodies_[b].body; }
    RigidBody& body(size_t b) { return bodies_[b].body; }
    const ContactParams& contact(size_t b) const { return bodies_[b].contact; }
    /// The contact of body b at its last sub-step.
    const ContactReport& lastContact(size_t b) const { return bodies_[b].report; }
    /// The deepest penetration of body b at any sub-step since it was added (m).
    double deepestPenetration(size_t b) const { return bodies_[b].deepest; }
    /// The deepest overlap of a particle of body b with one of another body, at any sub-step.
    double deepestBodyOverlap(size_t b) const { return bodies_[b].deepestOverlap; }
    const ContactSurface& ground() const { return *ground_; }
    /// Replaces the ground (the terrain as it is when more rock comes loose); the bodies keep
    /// their state. Throws strata::Error for none.
    void SetGround(std::unique_ptr<ContactSurface> ground);
    /// Body b without the particles whose keep flag is 0 (dissolved): RigidBody::Without, the
    /// kept particles' tangential springs kept, its contact as it was. With none kept the body
    /// is retired instead: it stays where it is and no longer moves or touches anything.
    /// Throws strata::Error unless keep has one flag per particle of b.
    void Reshape(size_t b, const std::vector<uint8_t>& keep);
    bool retired(size_t b) const { return bodies_[b].retired; }
    /// Sub-steps taken so far, over all islands (bodies advanced together count once).
    long substeps() const { return substeps_; }
    /// Lets resting bodies sleep by `rule` (none sleeps without). Throws strata::Error for a
    /// rule with a non-positive field.
    void SetSleep(const SleepRule& rule);
    bool asleep(size_t b) const { return bodies_[b].asleep; }
    /// Times a body fell asleep and woke, over all bodies.
    long sleeps() const { return sleeps_; }
    long wakes() const { return wakes_; }
    /// Wakes every sleeping body whose bounding sphere comes within `reach` of one of `points`
    /// (the ground changed there).
    void WakeNear(const std::vector<Eigen::Vector3d>& points, double reach);

    /// Advances every body by dt. `external[b]` (empty: none) is a wrench on body b held over
    /// the whole dt, e.g. the fluid's from the step that produced it (ParticleForcesWrench);
    /// gravity and the contact are evaluated at every sub-step.
    void Advance(double dt, const std::vector<Wrench>& external = {});

  private:
    struct Entry {
        RigidBody body;
        ContactParams contact;
        double stableStep;
        ContactState state;
        ContactReport report;
        double deepest = 0.0;
        double deepestOverlap = 0.0;
        bool retired = false;  ///< dissolved away: out of the world
        bool asleep = false;
        double still = 0.0;  ///< how long it has been slow and touching (s)
        Wrench held{};       ///< the external wrench it fell asleep under
        /// The ground patch it fell asleep on (valid: it rests on the ground alone): its centre
        /// of pressure relative to the body's centre, mean normal and RMS radius.
        struct Patch {
            bool valid = false;
            Eigen::Vector3d centre = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();
            double radius = 0.0;
        } patch{};
    };
    /// Body e would stay put under the external wrench w (its patch, or the held wrench).
    bool Holds(const Entry& e, const Wrench& w) const;
    void Wake(Entry& e);
    /// Wakes sleeping bodies whose external wrench moved off the one they fell asleep under.
    void WakeByLoad(const std::vector<Wrench>& external);
    /// After an island's step of dt: each member's stillness, and the island asleep once every
    /// member has been still for the rule's time; returns how many fell asleep.
    long UpdateSleep(const std::vector<size_t>& island, double dt,
                     const std::vector<Wrench>& external);
    /// Groups of bodies that may touch during a step of dt (each group in index order, groups by
    /// their first body): a body alone is a group of one.
    std::vector<std::vector<size_t>> Islands(double dt) const;
    /// The sub-step of body b now: its contact step, and at most d / 10 of motion.
    double SubStep(const Entry& e) const;
    /// Gravity, the ground and the external wrench on body b over a sub-step h.
    Wrench OwnWrench(size_t b, double h, const std::vector<Wrench>& external);
    /// Advances the bodies of one island together by dt; returns the sub-steps taken.
    long AdvanceIsland(const std::vector<size_t>& island, double dt,
                       const std::vector<Wrench>& external);
    std::unique_ptr<ContactSurface> ground_;
    Eigen::Vector3d gravity_;
    std::vector<Entry> bodies_;
    long substeps_ = 0;
    bool sleeping_ = false;
    SleepRule sleep_;
    long sleeps_ = 0, wakes_ = 0;
};

}  // namespace strata

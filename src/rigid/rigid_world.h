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
    };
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
};

}  // namespace strata

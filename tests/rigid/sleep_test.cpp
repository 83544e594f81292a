// Sleeping bodies (RigidWorld::SetSleep): a resting block sleeps and costs no sub-step, stays
// asleep under loads its ground can hold, and wakes under one that would slide or tip it, near
// ground that changed, or next to a moving body.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "src/common/error.h"
#include "src/rigid/rigid_world.h"
#include "tests/rigid/lattice_block.h"

namespace strata {
namespace {

constexpr double kG = 9.81, kD = 0.2, kMu = 0.6;
constexpr double kStep = 0.01;  // s, as a water step would be

/// A 4 x 4 x 2 block (0.8 x 0.8 x 0.4 m) dropped from 0.1 m onto the floor z = 0, in a world
/// whose bodies sleep once slower than d / 20 per second for 0.5 s.
struct Dropped {
    RigidWorld world{std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG)};
    Dropped(bool sleeping = true) {
        const RigidBody b = LatticeBlock(4, 4, 2, kD, Eigen::Vector3d(-0.4, -0.4, 0.1));
        world.Add(b, DesignContact(b, 2.0, kG, kMu));
        if (sleeping) world.SetSleep({0.05 * kD, 0.5, 0.05});
    }
    double Weight() const { return world.body(0).mass() * kG; }
    /// Advances until `t` (s) under the constant external wrench w.
    void RunFor(double t, const Wrench& w = {}) {
        const int n = int(std::lround(t / kStep));
        for (int s = 0; s < n; ++s) world.Advance(kStep, {w});
    }
};

TEST(Sleep, ARestingBlockSleepsWhereItWouldRestAndCostsNoSubStep) {
    Dropped awake(false), sleeping;
    awake.RunFor(3.0);
    sleeping.RunFor(3.0);
    ASSERT_TRUE(sleeping.world.asleep(0));
    EXPECT_EQ(sleeping.world.sleeps(), 1);
    EXPECT_EQ(sleeping.world.wakes(), 0);
    const Eigen::Vector3d at = sleeping.world.body(0).centre;
    const long substeps = sleeping.world.substeps();
    sleeping.RunFor(1.0);
    EXPECT_EQ(sleeping.world.substeps(), substeps);  // asleep: nothing to integrate
    EXPECT_EQ(sleeping.world.body(0).centre, at);    // and not a bit moved
    EXPECT_EQ(sleeping.world.body(0).KineticEnergy(), 0.0);
    // Where it sleeps is where the awake block rests: within a thousandth of a spacing.
    const double off = (at - awake.world.body(0).centre).norm();
    std::printf("asleep at %.3g d from the awake block's rest; %ld against %ld sub-steps\n",
                off / kD, substeps, awake.world.substeps());
    EXPECT_LT(off, 1e-3 * kD);
    EXPECT_LT(substeps, awake.world.substeps());
}

TEST(Sleep, StaysAsleepUnderALoadItsGroundHolds) {
    Dropped s;
    s.RunFor(3.0);
    ASSERT_TRUE(s.world.asleep(0));
    // A push along x of a fifth of the weight at the centre (half the friction cone: 0.3),
    // a lift of a third of it, a torque about x that moves the centre of pressure 0.1 m (the
    // patch's RMS radius: 0.8 m / sqrt(12) = 0.23 m for a square patch).
    Wrench w;
    w.force = {0.2 * s.Weight(), 0.0, 0.33 * s.Weight()};
    w.torque = {0.1 * 0.67 * s.Weight(), 0.0, 0.0};
    s.RunFor(1.0, w);
    EXPECT_TRUE(s.world.asleep(0));
    EXPECT_EQ(s.world.wakes(), 0);
}

TEST(Sleep, WakesUnderALoadThatWouldSlideTipOrLiftIt) {
    struct Case {
        const char* what;
        Wrench w;
    };
    const double m = Dropped().Weight();
    Case slide{"slide", {}}, tip{"tip", {}}, lift{"lift", {}}, twist{"twist", {}};
    slide.w.force = {0.35 * m, 0.0, 0.0};  // beyond half the cone (0.3)
    tip.w.torque = {0.0, 0.4 * m, 0.0};    // the centre of pressure 0.4 m out: the block's edge
    lift.w.force = {0.0, 0.0, 1.1 * m};
    twist.w.torque = {0.0, 0.0, 0.3 * m};  // beyond mu m g times the patch's mean radius 0.3 m
    for (const Case& c : {slide, tip, lift, twist}) {
        Dropped s;
        s.RunFor(3.0);
        ASSERT_TRUE(s.world.asleep(0)) << c.what;
        const Eigen::Vector3d at = s.world.body(0).centre;
        const Eigen::Quaterniond turned = s.world.body(0).orientation;
        s.RunFor(0.5, c.w);
        EXPECT_FALSE(s.world.asleep(0)) << c.what;
        EXPECT_EQ(s.world.wakes(), 1) << c.what;
        // And it moves: its centre, or (the twist) its turn about the centre.
        const double moved = (s.world.body(0).centre - at).norm() +
                             s.world.body(0).orientation.angularDistance(turned) * kD;
        EXPECT_GT(moved, 1e-3 * kD) << c.what;
    }
}

TEST(Sleep, WakesWhereTheGroundChangedOrAMovingBodyNears) {
    Dropped s;
    s.RunFor(3.0);
    ASSERT_TRUE(s.world.asleep(0));
    // Ground gone 2 m away: beyond its radius (0.6 m) and a spacing; then under it.
    s.world.WakeNear({Eigen::Vector3d(2.0, 0.0, 0.0)}, kD);
    EXPECT_TRUE(s.world.asleep(0));
    s.world.WakeNear({Eigen::Vector3d(0.3, 0.3, -0.1)}, kD);
    EXPECT_FALSE(s.world.asleep(0));
    s.RunFor(1.0);
    ASSERT_TRUE(s.world.asleep(0));  // asleep again where it lies
    // A block falling onto it: woken as the falling one comes within reach.
    const RigidBody falling = LatticeBlock(2, 2, 2, kD, Eigen::Vector3d(-0.2, -0.2, 1.0));
    s.world.Add(falling, DesignContact(falling, 4.0, kG, kMu));
    for (int k = 0; k < 100 && s.world.asleep(0); ++k) s.world.Advance(kStep, {});
    EXPECT_FALSE(s.world.asleep(0));
    EXPECT_GT(s.world.body(1).centre.z(), 0.45);  // it woke before the falling block landed
}

TEST(Sleep, RefusesARuleWithoutPositiveFields) {
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    EXPECT_THROW(world.SetSleep({0.0, 0.5, 0.05}), Error);
    EXPECT_THROW(world.SetSleep({0.01, -1.0, 0.05}), Error);
    EXPECT_THROW(world.SetSleep({0.01, 0.5, 0.0}), Error);
}

}  // namespace
}  // namespace strata

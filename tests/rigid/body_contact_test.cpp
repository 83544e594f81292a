// Body-body contact: two bodies' particles touch as spheres; a block lands on another and
// rests there; a head-on collision keeps the momentum; bodies apart move as if alone.
#include "src/rigid/body_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "src/common/error.h"
#include "src/rigid/rigid_world.h"
#include "tests/rigid/lattice_block.h"

namespace strata {
namespace {

constexpr double kG = 9.81;
constexpr double kD = 0.2;

/// An n x n x n block of spacing kD with its lowest corner's particle cube at `corner`.
RigidBody Cube(int n, const Eigen::Vector3d& corner) { return LatticeBlock(n, n, n, kD, corner); }

TEST(BodyPairWrench, OverlappingParticlesPushApartEquallyAndOppositely) {
    RigidBody a({{0.0, 0.0, 0.0}}, kD, 2500.0);
    RigidBody b({{0.15, 0.0, 0.0}}, kD, 2500.0);  // 0.05 overlap along x
    const ContactParams c = DesignContact(a, 1.0, kG, 0.6);
    const PairWrench w = BodyPairWrench(a, b, c);
    EXPECT_EQ(w.touching, 1);
    EXPECT_NEAR(w.maxPenetration, 0.05, 1e-12);
    EXPECT_NEAR(w.onA.force.x(), -c.stiffness * 0.05, 1e-9 * c.stiffness);  // a pushed to -x
    EXPECT_NEAR(w.onA.force.y(), 0.0, 1e-12);
    EXPECT_EQ(w.onB.force, -w.onA.force);
    b.centre.x() = 0.25;  // apart
    EXPECT_EQ(BodyPairWrench(a, b, c).touching, 0);
    RigidBody coarse({{0.1, 0.0, 0.0}}, 2.0 * kD, 2500.0);
    EXPECT_THROW(BodyPairWrench(a, coarse, c), Error);
}

TEST(BodyContact, ABlockDroppedOnAnotherRestsOnIt) {
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    const RigidBody below = Cube(4, {0.0, 0.0, 0.0});
    const RigidBody above = Cube(3, {0.1, 0.1, 4 * kD + 0.5});  // 0.5 m above its top
    world.Add(below, DesignContact(below, 4.0, kG, 0.6));
    world.Add(above, DesignContact(above, 4.0, kG, 0.6));
    for (int s = 0; s < 300; ++s) world.Advance(0.01);  // 3 s
    const RigidBody& top = world.body(1);
    std::printf("landed: centre z %.4f m, deepest overlap %.4f d, speed %.2e m/s\n", top.centre.z(),
                world.deepestBodyOverlap(1) / kD, top.Velocity().norm());
    // Its centre 1.5 layers above the lower block's top face when resting on it; offset by half a
    // spacing, its bottom particles nest in the hollows between the lower top layer's spheres,
    // d (1 - 1 / sqrt(2)) = 0.29 d lower.
    const double resting = 4 * kD + 1.5 * kD;
    EXPECT_NEAR(top.centre.z(), resting, 0.5 * kD);
    EXPECT_LT(world.deepestBodyOverlap(1), 0.5 * kD);
    EXPECT_LT(world.deepestPenetration(0), 0.5 * kD);
    EXPECT_LT(top.Velocity().norm(), 1e-3);
    EXPECT_LT(world.body(0).Velocity().norm(), 1e-3);
    // Without each other the upper block falls through to the floor.
    RigidWorld apart(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    apart.Add(above, DesignContact(above, 4.0, kG, 0.6));
    for (int s = 0; s < 300; ++s) apart.Advance(0.01);
    EXPECT_LT(apart.body(0).centre.z(), 2 * kD);
}

TEST(BodyContact, AHeadOnCollisionKeepsTheMomentum) {
    // No gravity, the floor far below: two blocks meet at 2 m/s each.
    RigidWorld world(std::make_unique<FloorPlane>(-100.0), Eigen::Vector3d::Zero());
    RigidBody a = Cube(3, {0.0, 0.0, 0.0}), b = Cube(2, {1.0, 0.05, 0.1});
    a.SetVelocity({2.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
    b.SetVelocity({-2.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
    const Eigen::Vector3d before = a.momentum + b.momentum;
    world.Add(a, DesignContact(a, 4.0, kG, 0.6));
    world.Add(b, DesignContact(b, 4.0, kG, 0.6));
    for (int s = 0; s < 100; ++s) world.Advance(0.005);  // 0.5 s: they meet at ~0.1 s
    const Eigen::Vector3d after = world.body(0).momentum + world.body(1).momentum;
    EXPECT_LT((after - before).norm(), 1e-9 * a.momentum.norm());
    EXPECT_LT(world.deepestBodyOverlap(0), 0.5 * kD);
    // 27 particles against 8: between a perfectly inelastic collision (both at 38/35 m/s)
    // and an elastic one (a at 6/35, b at 146/35 m/s), and parting: b faster than a.
    const double va = world.body(0).Velocity().x(), vb = world.body(1).Velocity().x();
    std::printf("collision: a %.4f m/s, b %.4f m/s, deepest overlap %.4f d\n", va, vb,
                world.deepestBodyOverlap(0) / kD);
    EXPECT_GT(va, 6.0 / 35.0 - 1e-9);
    EXPECT_LT(va, 38.0 / 35.0);
    EXPECT_GT(vb, 38.0 / 35.0);
    EXPECT_LT(vb, 146.0 / 35.0 + 1e-9);
}

TEST(BodyContact, BodiesApartMoveAsIfAlone) {
    const RigidBody a = Cube(3, {0.0, 0.0, 0.5}), b = Cube(2, {3.0, 0.0, 0.8});
    RigidWorld both(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    both.Add(a, DesignContact(a, 4.0, kG, 0.6));
    both.Add(b, DesignContact(b, 4.0, kG, 0.6));
    RigidWorld onlyA(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    onlyA.Add(a, DesignContact(a, 4.0, kG, 0.6));
    RigidWorld onlyB(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    onlyB.Add(b, DesignContact(b, 4.0, kG, 0.6));
    for (int s = 0; s < 100; ++s) {
        both.Advance(0.01);
        onlyA.Advance(0.01);
        onlyB.Advance(0.01);
    }
    EXPECT_EQ(both.body(0).centre, onlyA.body(0).centre);
    EXPECT_EQ(both.body(0).momentum, onlyA.body(0).momentum);
    EXPECT_EQ(both.body(1).centre, onlyB.body(0).centre);
    EXPECT_EQ(both.body(1).angularMomentum, onlyB.body(0).angularMomentum);
}

}  // namespace
}  // namespace strata

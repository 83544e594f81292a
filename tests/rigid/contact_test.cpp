// Penalty contact with the ground: resting penetration of the spring model, Coulomb sliding on
// a slope, holding on a steeper friction, the heightfield surface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "src/common/error.h"
#include "src/rigid/rigid_world.h"

namespace strata {
namespace {

constexpr double kG = 9.81;

/// A block of nx x ny x nz particles of spacing d resting on z = 0 (faces just touching),
/// turned by `tilt` about y and raised by `lift` along the turned z.
RigidBody Block(int nx, int ny, int nz, double d, double tilt = 0.0, double lift = 0.0) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
    std::vector<Eigen::Vector3d> p;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                p.push_back(r * (d * Eigen::Vector3d(i + 0.5 - nx / 2.0, j + 0.5, k + 0.5) +
                                 Eigen::Vector3d(0, 0, lift)));
    return RigidBody(p, d, 2500.0);
}

TEST(ContactWrench, ABlockAtRestSinksByItsColumnsWeight) {
    const double d = 0.2;
    RigidBody body = Block(4, 3, 2, d);
    const ContactParams c = DesignContact(body, 5.0, kG, 0.6);
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    world.Add(body, c);
    for (int s = 0; s < 300; ++s) world.Advance(0.01);
    // Each bottom particle carries its column of 2: delta = 2 m g / k.
    const double want = 2.0 * world.body(0).particleMass() * kG / c.stiffness;
    EXPECT_NEAR(world.lastContact(0).maxPenetration, want, 0.01 * want);
    EXPECT_EQ(world.lastContact(0).touching, 12);
    EXPECT_LT(world.lastContact(0).maxPenetration, d / 20);
    EXPECT_LT(world.body(0).KineticEnergy(), 1e-9 * world.body(0).mass() * kG * d);
}

TEST(ContactWrench, BlockSlidesDownASlopeAtCoulombsAcceleration) {
    // A plane z = -tan(theta) x as a 2 x 2 heightfield (bilinear holds it exactly).
    const double theta = 30.0 * M_PI / 180.0, mu = 0.2, d = 0.2, t = std::tan(theta);
    auto ground = std::make_unique<HeightfieldSurface>(
        2, 2, -50.0, -50.0, 100.0, 100.0, std::vector<double>{50 * t, -50 * t, 50 * t, -50 * t});
    RigidBody body = Block(4, 3, 2, d, theta);
    RigidWorld world(std::move(ground), Eigen::Vector3d(0, 0, -kG));
    world.Add(body, DesignContact(body, 5.0, kG, mu));
    const Eigen::Vector3d down(std::cos(theta), 0.0, -std::sin(theta));
    for (int s = 0; s < 50; ++s) world.Advance(0.01);  // 0.5 s: settle onto the slope
    const double v1 = world.body(0).Velocity().dot(down);
    for (int s = 0; s < 50; ++s) world.Advance(0.01);
    const double v2 = world.body(0).Velocity().dot(down);
    const double a = (v2 - v1) / 0.5, want = kG * (std::sin(theta) - mu * std::cos(theta));
    std::printf("slide: a = %.5f m/s^2, Coulomb %.5f\n", a, want);
    EXPECT_NEAR(a, want, 0.02 * want) << "v " << v1 << " -> " << v2;
    EXPECT_LT(world.body(0).AngularVelocity().norm(), 1e-3);  // slides, does not tumble
}

TEST(ContactWrench, BlockSticksOnASlopeBelowItsFrictionAngle) {
    const double theta = 20.0 * M_PI / 180.0, mu = 0.6, d = 0.2, t = std::tan(theta);
    auto ground = std::make_unique<HeightfieldSurface>(
        2, 2, -50.0, -50.0, 100.0, 100.0, std::vector<double>{50 * t, -50 * t, 50 * t, -50 * t});
    RigidBody body = Block(4, 3, 2, d, theta);
    RigidWorld world(std::move(ground), Eigen::Vector3d(0, 0, -kG));
    world.Add(body, DesignContact(body, 5.0, kG, mu));
    for (int s = 0; s < 100; ++s) world.Advance(0.01);
    const Eigen::Vector3d at1 = world.body(0).centre;
    for (int s = 0; s < 100; ++s) world.Advance(0.01);
    // The tangential springs hold it: no creep (a damper alone would let it creep at
    // M g sin(theta) / (n c), 1.5 cm/s here).
    EXPECT_LT((world.body(0).centre - at1).norm(), 1e-6);
    EXPECT_LT(world.body(0).Velocity().norm(), 1e-5);
    EXPECT_LT((world.body(0).centre - body.centre).norm(), 0.01 * d);
}

TEST(HeightfieldSurface, BilinearHeightAndNormalClampedBeyondTheNodes) {
    // h = x + 2 y on [0, 2] x [0, 1] (2 x 2 cells of 1 m).
    const HeightfieldSurface s(3, 2, 0.0, 0.0, 1.0, 1.0, {0, 1, 2, 2, 3, 4});
    EXPECT_DOUBLE_EQ(s.Height(1.5, 0.25), 2.0);
    EXPECT_TRUE(s.Normal(0.7, 0.6).isApprox(Eigen::Vector3d(-1, -2, 1).normalized()));
    EXPECT_DOUBLE_EQ(s.Height(5.0, 0.5), 3.0);  // x clamped to 2
    EXPECT_TRUE(s.Normal(5.0, 0.5).isApprox(Eigen::Vector3d(0, -2, 1).normalized()));
    EXPECT_THROW(HeightfieldSurface(1, 2, 0, 0, 1, 1, {0, 0}), Error);
    EXPECT_THROW(HeightfieldSurface(2, 2, 0, 0, 1, 1, {0, 0, 0}), Error);
}

TEST(StableContactStep, UndampedIsTheSpringsStabilityLimitHalved) {
    ContactParams c;
    c.stiffness = 3.0e6;
    c.tangentialStiffness = 1.0e6;
    c.damping = 0.0;
    const double omega = std::sqrt(4.0 * 3.0e6 + 2.0 * 1.0e6);  // omega_max for m = 1
    EXPECT_DOUBLE_EQ(StableContactStep(c, 1.0), 1.0 / omega);
    c.damping = 2.0 * std::sqrt(c.stiffness);
    EXPECT_LT(StableContactStep(c, 1.0), 0.5 / omega);
}

}  // namespace
}  // namespace strata

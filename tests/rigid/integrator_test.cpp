// The rigid-body step: free fall exact to rounding, torque-free rotation near the intermediate
// axis (the Dzhanibekov flip) with L kept and the energy error bounded, a symmetric top's
// precession, force accumulation.
#include "src/rigid/integrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "src/common/error.h"
#include "src/rigid/rigid_world.h"
#include "tests/rigid/lattice_block.h"

namespace strata {
namespace {

// Symplectic Euler under constant g: v_n = v_0 + n h g and x_n = x_0 + n h v_0 + h^2 g n(n+1)/2,
// whatever the step count; what is left is rounding.
TEST(StepRigidBody, FreeFallIsExactToRounding) {
    RigidBody body = LatticeBlock(3, 2, 2, 0.1, Eigen::Vector3d(5, 5, 100));
    const Eigen::Vector3d x0 = body.centre, v0(0.3, -0.2, 1.5), g(0, 0, -9.81);
    const Eigen::Quaterniond q0 = body.orientation;
    body.SetVelocity(v0, Eigen::Vector3d::Zero());
    const double h = 1e-3;
    const long n = 4000;
    for (long s = 0; s < n; ++s) StepRigidBody(body, GravityWrench(body, g), h);
    const Eigen::Vector3d v = v0 + double(n) * h * g;
    const Eigen::Vector3d x = x0 + double(n) * h * v0 + h * h * g * double(n) * double(n + 1) / 2;
    EXPECT_LT((body.Velocity() - v).norm(), 1e-12 * v.norm()) << body.Velocity().transpose();
    EXPECT_LT((body.centre - x).norm(), 1e-12 * x.norm()) << (body.centre - x).transpose();
    EXPECT_TRUE(body.orientation.isApprox(q0, 1e-15));
    EXPECT_EQ(body.angularMomentum, Eigen::Vector3d::Zero());
}

struct SpinRecord {
    double maxEnergyError = 0.0;  ///< relative, over the run
    double firstTenth = 0.0;      ///< the same over the first and last tenths
    double lastTenth = 0.0;
    int flips = 0;  ///< sign changes of the body's momentum along its middle axis
    Eigen::Vector3d finalL;
};

// A 6 x 4 x 2 block (principal moments in the ratio 20 : 40 : 52) spun at 5 rad/s about its
// intermediate axis, 0.2 % off it: the spin flips over and back again and again.
SpinRecord Spin(double dt, double duration) {
    RigidBody body = LatticeBlock(6, 4, 2, 0.1, Eigen::Vector3d(0, 0, 0));
    const Eigen::Vector3d omegaBody(0.01, 5.0, 0.01);
    body.angularMomentum = body.orientation * body.principalMoments().cwiseProduct(omegaBody);
    const Eigen::Vector3d L = body.angularMomentum;
    const double e0 = body.KineticEnergy();
    const long n = long(std::llround(duration / dt));
    SpinRecord r;
    double previous = 1.0;
    for (long s = 1; s <= n; ++s) {
        StepRigidBody(body, Wrench{}, dt);
        const double err = std::fabs(body.KineticEnergy() - e0) / e0;
        r.maxEnergyError = std::max(r.maxEnergyError, err);
        if (s <= n / 10) r.firstTenth = std::max(r.firstTenth, err);
        if (s > n - n / 10) r.lastTenth = std::max(r.lastTenth, err);
        const double middle = (body.orientation.conjugate() * body.angularMomentum)[1];
        if (middle * previous < 0.0) ++r.flips;
        previous = middle;
    }
    EXPECT_EQ(body.angularMomentum, L);  // no torque: the world L is never touched
    EXPECT_NEAR(body.orientation.norm(), 1.0, 1e-14);
    r.finalL = body.angularMomentum;
    return r;
}

// 1000 s at |omega| dt = 0.05 (100,000 steps): the energy error stays below 1e-4 and does not
// grow (measured 3.1e-5, the same in the first and the last tenth), and the flip recurs (155
// times).
TEST(StepRigidBody, TorqueFreeSpinNearTheIntermediateAxisKeepsLAndBoundsTheEnergy) {
    const SpinRecord r = Spin(0.01, 1000.0);
    std::printf("energy error %.3g (first tenth %.3g, last %.3g), %d flips\n", r.maxEnergyError,
                r.firstTenth, r.lastTenth, r.flips);
    EXPECT_LT(r.maxEnergyError, 1e-4);
    EXPECT_LT(r.lastTenth, 1.5 * r.firstTenth + 1e-12);
    EXPECT_GE(r.flips, 100);
}

TEST(StepRigidBody, TheRotationsEnergyErrorIsSecondOrder) {
    const double coarse = Spin(0.02, 100.0).maxEnergyError;
    const double fine = Spin(0.01, 100.0).maxEnergyError;
    std::printf("energy error %.3g at dt 0.02, %.3g at 0.01\n", coarse, fine);
    EXPECT_GT(coarse / fine, 3.5);
    EXPECT_LT(coarse / fine, 4.5);
}

struct PrecessionRecord {
    double phaseError = 0.0;  ///< |phi(T) - |L| T / I_1| (rad), phi the axis's azimuth about L
    double coneError = 0.0;   ///< largest change of the angle between the axis and L (rad)
    double turns = 0.0;       ///< precession turns over the run
};

// A symmetric top without torque: a 2 x 2 x 5 block (I_1 = I_2 = 29/12 M d^2 across its long
// axis e_3, I_3 = 8/12 M d^2 along it) spun about (1, 0, 4) rad/s. Its angular velocity is
// omega = L / I_1 + Pi_3 (1 / I_3 - 1 / I_1) e_3, so de_3/dt = omega x e_3 = (L / I_1) x e_3:
// e_3 turns about the fixed L at |L| / I_1 on a cone of constant angle (Landau & Lifshitz,
// Mechanics, section 33).
PrecessionRecord Precess(double dt, double duration) {
    RigidBody body = LatticeBlock(2, 2, 5, 0.1, Eigen::Vector3d(0, 0, 0));
    body.SetVelocity(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 4.0));
    const Eigen::Vector3d& m = body.principalMoments();
    int axis = 0;  // the moment unlike the other two
    for (int k = 0; k < 3; ++k)
        if (std::fabs(m[(k + 1) % 3] - m[(k + 2) % 3]) < 1e-12 * m.norm()) axis = k;
    const double transverse = m[(axis + 1) % 3];
    const Eigen::Vector3d L = body.angularMomentum, l = L.normalized();
    const Eigen::Vector3d u = l.unitOrthogonal(), w = l.cross(u);
    auto symmetryAxis = [&] { return body.orientation * Eigen::Vector3d::Unit(axis); };
    const double cone0 = std::acos(std::clamp(symmetryAxis().dot(l), -1.0, 1.0));
    auto azimuth = [&] { return std::atan2(symmetryAxis().dot(w), symmetryAxis().dot(u)); };
    PrecessionRecord r;
    double phi = 0.0, previous = azimuth();
    const long n = long(std::llround(duration / dt));
    for (long s = 0; s < n; ++s) {
        StepRigidBody(body, Wrench{}, dt);
        const double now = azimuth();
        phi += std::remainder(now - previous, 2.0 * M_PI);
        previous = now;
        const double cone = std::acos(std::clamp(symmetryAxis().dot(l), -1.0, 1.0));
        r.coneError = std::max(r.coneError, std::fabs(cone - cone0));
    }
    const double want = L.norm() / transverse * double(n) * dt;
    r.phaseError = std::fabs(phi - want);
    r.turns = want / (2.0 * M_PI);
    return r;
}

// The precession rate is kept to second order: 25 s (5.9 turns) at dt = 1 ms and 2 ms; measured
// phase errors 4.5e-6 and 1.1e-6 rad, the cone angle within 6e-8 rad.
TEST(StepRigidBody, SymmetricTopPrecessesAtLOverTheTransverseMoment) {
    const PrecessionRecord coarse = Precess(2e-3, 25.0), fine = Precess(1e-3, 25.0);
    std::printf(
        "precession: %.1f turns, phase error %.3g rad at dt 2 ms, %.3g at 1 ms; cone "
        "angle within %.3g rad\n",
        fine.turns, coarse.phaseError, fine.phaseError, fine.coneError);
    EXPECT_GT(fine.turns, 5.0);
    EXPECT_LT(fine.phaseError, 1e-5);
    EXPECT_LT(fine.coneError, 1e-6);
    EXPECT_GT(coarse.phaseError / fine.phaseError, 3.5);
    EXPECT_LT(coarse.phaseError / fine.phaseError, 4.5);
}

TEST(ParticleForcesWrench, SumsForcesAndTorquesAboutTheCentre) {
    RigidBody body = LatticeBlock(3, 3, 2, 0.2, Eigen::Vector3d(1, 2, 3));
    body.orientation =
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())) * body.orientation;
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    std::vector<Eigen::Vector3d> f(body.size());
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < f.size(); ++i) {
        f[i] = Eigen::Vector3d(g(rng), g(rng), g(rng));
        force += f[i];
        torque += (body.ParticlePosition(i) - body.centre).cross(f[i]);
    }
    const Wrench w = ParticleForcesWrench(body, f);
    EXPECT_LT((w.force - force).norm(), 1e-12);
    EXPECT_LT((w.torque - torque).norm(), 1e-12);
    // The same force on every particle acts at the centre of mass: no torque.
    const Wrench uniform = ParticleForcesWrench(
        body, std::vector<Eigen::Vector3d>(body.size(), Eigen::Vector3d(0, 0, -5)));
    EXPECT_LT(uniform.torque.norm(), 1e-12);
    EXPECT_DOUBLE_EQ(uniform.force.z(), -5.0 * double(body.size()));
    EXPECT_THROW(ParticleForcesWrench(body, {Eigen::Vector3d::Zero()}), Error);
}

TEST(RigidWorld, OneExternalWrenchPerBodyOrNone) {
    RigidWorld world(std::make_unique<FloorPlane>(-100.0), Eigen::Vector3d(0, 0, -9.81));
    RigidBody body = LatticeBlock(2, 2, 2, 0.1, Eigen::Vector3d::Zero());
    world.Add(body, DesignContact(body, 5.0, 9.81, 0.5));
    EXPECT_THROW(world.Advance(0.01, {Wrench{}, Wrench{}}), Error);
    world.Advance(0.01, {Wrench{}});
    EXPECT_GT(world.substeps(), 0);
}

}  // namespace
}  // namespace strata

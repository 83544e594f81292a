// Rigid bodies in the particle core (cuda/body_coupling.h): body particles follow their poses,
// and the fluid's force on them is exactly the opposite of their boundary force on the fluid.
#include "cuda/body_coupling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "cuda/sph_kernels.h"
#include "src/common/error.h"
#include "src/rigid/fluid_coupling.h"
#include "src/validation/body_tank_scene.h"
#include "tests/common/expect_error.h"

namespace strata {
namespace {

/// A 0.5 m tank of 10 particles per 0.5 m with one 4 d rock cube in the middle of the water.
BodyTankScene SubmergedCube() {
    return MakeBodyTankScene(0.5f, 0.5f, 0.5f, 10,
                             {Box{{0.15f, 0.15f, 0.15f}, {0.35f, 0.35f, 0.35f}}}, Backend::Cpu);
}

/// A 0.5 m tank of 8 particles per 0.5 m with two 3 d cubes side by side at mid-depth.
BodyTankScene TwoCubes() {
    return MakeBodyTankScene(0.5f, 0.5f, 0.5f, 8,
                             {Box{{0.0625f, 0.1875f, 0.1875f}, {0.1875f, 0.3125f, 0.3125f}},
                              Box{{0.3125f, 0.1875f, 0.1875f}, {0.4375f, 0.3125f, 0.3125f}}},
                             Backend::Cpu);
}

/// Box k of the scene as a rigid body of density 2500 from its particles where they start.
RigidBody BoxBody(const BodyTankScene& s, size_t k) {
    std::vector<Eigen::Vector3d> points;
    for (uint32_t id : s.boxIds[k]) {
        const Vec4& x = s.particles.pos[id];
        points.emplace_back(x.x, x.y, x.z);
    }
    return RigidBody(points, s.spacing, 2500.0);
}

/// Body 0 = the cube's particles, offsets from the cube's centre; returns that centre.
Vec3 AttachCube(Simulation& sim, const BodyTankScene& s) {
    const Box& b = s.boxes[0];
    const Vec3 c = 0.5f * (b.lo + b.hi);
    AttachBoxAsBody(sim, s, 0, c);
    return c;
}

/// The body's force is the opposite of the boundary pressure term AccelerationAt gives the
/// fluid from the body's particles (MirroredPressureSum), recomputed here in double by brute
/// force over all fluid-body pairs
/// (no grid) from the step's own positions, densities and pressures.
TEST(BodyCoupling, FluidForceIsMinusTheBoundaryForceOnTheFluid) {
    const BodyTankScene s = SubmergedCube();
    Simulation sim(s.config, s.particles);
    const Vec3 c = AttachCube(sim, s);
    const HostParticles before = sim.Snapshot();  // the positions the step sees
    sim.Step();
    const HostParticles after = sim.Snapshot();  // its densities and pressures
    const std::vector<BodyLoad> loads = sim.BodyLoads();
    ASSERT_EQ(loads.size(), 1u);

    const KernelConstants k = MakeKernelConstants(s.config.sph.supportRadius);
    const double psi = double(s.config.sph.restDensity) * std::pow(double(s.spacing), 3);
    const double m = s.config.sph.particleMass;
    double fluid[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
    for (size_t f = 0; f < before.size(); ++f) {
        if (KindOf(before.pos[f]) != int(ParticleKind::Fluid)) continue;
        const double rho = after.density[f];
        const double pOverRho2 = after.pressure[f] / (rho * rho);
        for (uint32_t b : s.boxIds[0]) {
            const Vec3 r = Xyz(before.pos[f]) - Xyz(before.pos[b]);
            const float r2 = Norm2(r);
            if (r2 >= k.h2) continue;
            const Vec3 g = CubicGradW(r, std::sqrt(r2), k);
            // m a_f|_b = -m Psi_b (p_f + p_b) / rho_f^2 gradW(x_f - x_b) with the body's
            // pressure extrapolated, p_b = max(p_f + rho_f g . (x_b - x_f), 0); the body gets
            // minus that. (The viscosity term is 0: nothing moves before the first step.)
            const double pb = std::max(pOverRho2 + 9.81 * double(r.z) / rho, 0.0);
            const double a = -psi * (pOverRho2 + pb);
            const double gf[3] = {g.x, g.y, g.z};
            const Vec3 arm = Xyz(before.pos[b]) - c;
            const double ar[3] = {arm.x, arm.y, arm.z};
            double fb[3];
            for (int i = 0; i < 3; ++i) {
                fb[i] = -m * a * gf[i];
                fluid[i] += m * a * gf[i];
            }
            torque[0] += ar[1] * fb[2] - ar[2] * fb[1];
            torque[1] += ar[2] * fb[0] - ar[0] * fb[2];
            torque[2] += ar[0] * fb[1] - ar[1] * fb[0];
        }
    }
    const double archimedes = double(s.config.sph.restDensity) * 9.81 * std::pow(0.2, 3);
    std::printf("body force (%.6g, %.6g, %.6g) N, fluid's (%.6g, %.6g, %.6g) N, rho0 g V %.6g N\n",
                loads[0].force[0], loads[0].force[1], loads[0].force[2], fluid[0], fluid[1],
                fluid[2], archimedes);
    for (int i = 0; i < 3; ++i) {
        // float terms summed in float per particle: agreement to float rounding of the total
        EXPECT_NEAR(loads[0].force[i], -fluid[i], 2e-5 * archimedes) << "axis " << i;
        EXPECT_NEAR(loads[0].torque[i], torque[i], 2e-5 * archimedes * 0.2) << "axis " << i;
    }
}

/// Body particles go to centre + R o with velocity v + omega x (R o), whatever the sort did.
TEST(BodyCoupling, ParticlesFollowTheirPose) {
    const BodyTankScene s = SubmergedCube();
    Simulation sim(s.config, s.particles);
    const Vec3 c = AttachCube(sim, s);
    sim.Step();  // sorted once: the body arrays must have travelled with the particles
    BodyPose pose;
    pose.centre = c + Vec3{0.01f, -0.02f, 0.03f};
    const float a = 0.3f, ca = std::cos(a), sa = std::sin(a);  // about z
    pose.row0 = {ca, -sa, 0.0f};
    pose.row1 = {sa, ca, 0.0f};
    pose.row2 = {0.0f, 0.0f, 1.0f};
    pose.velocity = {0.1f, 0.2f, -0.3f};
    pose.angularVelocity = {0.0f, 0.0f, 2.0f};
    sim.SetBodyPoses({pose});
    const HostParticles h = sim.Snapshot();
    for (uint32_t id : s.boxIds[0]) {
        const Vec3 o = Xyz(s.particles.pos[id]) - c;
        const Vec3 r{ca * o.x - sa * o.y, sa * o.x + ca * o.y, o.z};
        const Vec3 x = pose.centre + r;
        const Vec3 v = pose.velocity + Cross(pose.angularVelocity, r);
        EXPECT_NEAR(h.pos[id].x, x.x, 1e-6f);
        EXPECT_NEAR(h.pos[id].y, x.y, 1e-6f);
        EXPECT_NEAR(h.pos[id].z, x.z, 1e-6f);
        EXPECT_NEAR(h.vel[id].x, v.x, 1e-6f);
        EXPECT_NEAR(h.vel[id].y, v.y, 1e-6f);
        EXPECT_NEAR(h.vel[id].z, v.z, 1e-6f);
    }
    // The walls and the water are not bodies: untouched by the pose.
    const HostParticles s0 = s.particles;
    const size_t wall = s.particles.size() - 1;
    EXPECT_EQ(h.pos[wall].x, s0.pos[wall].x);
    EXPECT_EQ(h.pos[wall].z, s0.pos[wall].z);
}

/// Two-way coupling end to end (FluidCoupling): a 2500 kg/m^3 cube of 3 d released in the
/// middle of a 0.5 m tank (d = 0.0625 m) sinks, lands on the floor later than free fall would
/// and stays there.
TEST(BodyCoupling, HeavyCubeSinksToTheFloorAndStays) {
    const BodyTankScene s = MakeBodyTankScene(
        0.5f, 0.5f, 0.5f, 8, {Box{{0.1875f, 0.1875f, 0.1875f}, {0.375f, 0.375f, 0.375f}}},
        Backend::Cpu);
    const double d = s.spacing;
    const RigidBody cube = BoxBody(s, 0);
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -9.81));
    world.Add(cube, DesignContact(cube, 1.0, 9.81, 0.6));
    Simulation sim(s.config, s.particles);
    FluidCoupling coupling(sim, world, s.boxIds);
    const RigidBody& b = world.body(0);
    const double volume = double(b.size()) * d * d * d;
    double landed = -1.0, highestAfter = -1.0;
    coupling.AdvanceTo(1.2, [&] {
        double bottom = 1e30;
        for (size_t i = 0; i < b.size(); ++i)
            bottom = std::min(bottom, b.ParticlePosition(i).z() - 0.5 * d);
        if (landed < 0.0 && bottom < 0.1 * d) landed = sim.time();
        if (landed >= 0.0) highestAfter = std::max(highestAfter, bottom);
        return true;
    });
    std::printf("%zu particles, %.3g m^3: landed at %.3f s, highest after %.3f d; deepest %.3f d\n",
                b.size(), volume, landed, highestAfter / d, world.deepestPenetration(0) / d);
    // Free fall from 0.1875 m takes 0.196 s; with the lift (3/5 g) at least 0.25 s, drag more.
    EXPECT_GT(landed, 0.25);
    EXPECT_LT(landed, 1.0);
    EXPECT_LT(highestAfter, 0.25 * d);  // stays down
    EXPECT_LT(world.deepestPenetration(0), 0.5 * d);
}

/// A river's reserve water has creation ids too (after the rest of the scene): a body in a scene
/// with a reserve is attached and moves as in one without, to the bit (the coupling's per-id tables
/// once stopped short of the reserve, and the CUDA run of the Jacksboro river at 30 m faulted).
TEST(BodyCoupling, ABodyInASceneWithARiversReserveMovesAsWithout) {
    const BodyTankScene s = SubmergedCube();
    HostParticles withReserve = s.particles;
    for (int k = 0; k < 3; ++k) {
        withReserve.Add({0.05f + 0.05f * float(k), 0.05f, 0.45f}, ParticleKind::Reserve);
        withReserve.dissolvedAt.back() = 1e9f;  // emitted never
    }
    auto run = [&](const HostParticles& particles) {
        const RigidBody cube = BoxBody(s, 0);
        RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -9.81));
        world.Add(cube, DesignContact(cube, 1.0, 9.81, 0.6));
        Simulation sim(s.config, particles);
        EXPECT_EQ(sim.totalCount(), particles.size());
        FluidCoupling coupling(sim, world, s.boxIds);
        for (int k = 0; k < 20; ++k) coupling.Step();
        return world.body(0).centre;
    };
    const Eigen::Vector3d plain = run(s.particles), reserved = run(withReserve);
    EXPECT_LT(plain.z(), 0.25 - 0.01 * s.spacing);  // it sank
    // Reserve water is inert until emitted and sums skip it in a fixed order: the same bits.
    EXPECT_EQ(reserved, plain);
}

/// A body keeps dissolving while other pieces come loose: a second body attaches after some of
/// the first one's particles have dissolved (the attach once refused them as "not solid",
/// which stopped the Jacksboro river at 30 m when a second piece came loose).
TEST(BodyCoupling, ASecondBodyAttachesAfterTheFirstHasPartlyDissolved) {
    BodyTankScene s = TwoCubes();
    s.config.dissolution.enabled = true;
    s.config.dissolution.model = DissolutionModel::Paper;
    for (uint32_t id : s.boxIds[0]) s.particles.activation[id] = 0.0f;  // goes at once
    for (uint32_t id : s.boxIds[1]) s.particles.activation[id] = 1e9f;  // never
    auto body = [&](size_t k) { return BoxBody(s, k); };
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -9.81));
    Simulation sim(s.config, s.particles);
    FluidCoupling coupling(sim, world, {});
    world.Add(body(0), DesignContact(body(0), 1.0, 9.81, 0.6));
    coupling.Attach({s.boxIds[0]});
    for (int k = 0; k < 5; ++k) coupling.Step();
    size_t gone = 0;
    const HostParticles h = sim.Snapshot();
    for (uint32_t id : s.boxIds[0]) gone += h.dissolvedAt[id] >= 0.0f;
    ASSERT_GT(gone, 0u);
    world.Add(body(1), DesignContact(body(1), 1.0, 9.81, 0.6));
    ASSERT_NO_THROW(coupling.Attach({s.boxIds[1]}));
    for (int k = 0; k < 20; ++k) coupling.Step();
    EXPECT_LT(world.body(1).centre.z(), body(1).centre.z());  // it sinks
}

/// A body that loses particles (dissolved) is reshaped: its kept particles stay where they are
/// and go on moving with it in its new frame, the lost ones belong to no body any more (the
/// poses no longer move them), and the body's mass is that of what is left; a body dissolved
/// away is retired.
TEST(BodyCoupling, AReshapedBodyKeepsItsParticlesInPlaceAndLosesTheRest) {
    const BodyTankScene s = SubmergedCube();
    const RigidBody cube = BoxBody(s, 0);
    RigidWorld world(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -9.81));
    world.Add(cube, DesignContact(cube, 1.0, 9.81, 0.6));
    Simulation sim(s.config, s.particles);
    FluidCoupling coupling(sim, world, s.boxIds);
    for (int k = 0; k < 10; ++k) coupling.Step();
    const std::vector<uint32_t>& ids = s.boxIds[0];
    std::vector<uint8_t> keep(ids.size());
    for (size_t k = 0; k < ids.size(); ++k) keep[k] = s.particles.pos[ids[k]].z < 0.25f;
    const HostParticles before = sim.Snapshot();
    const double mass = world.body(0).mass();
    coupling.Reshape({{0, keep}});
    EXPECT_NEAR(world.body(0).mass(), 0.5 * mass, 1e-9 * mass);
    EXPECT_EQ(coupling.particleIds(0).size(), ids.size() / 2);
    const HostParticles after = sim.Snapshot();
    float moved = 0.0f;  // float poses: centre + R o rounds at ~1e-7 m in a 0.5 m tank
    for (size_t k = 0; k < ids.size(); ++k)
        moved = std::max(moved, std::sqrt(Norm2(Xyz(after.pos[ids[k]]) - Xyz(before.pos[ids[k]]))));
    std::printf("reshape: the particles moved by at most %.2e m\n", moved);
    EXPECT_LT(moved, 1e-6f);
    for (int k = 0; k < 10; ++k) coupling.Step();
    const HostParticles later = sim.Snapshot();
    for (size_t k = 0; k < ids.size(); ++k) {
        if (keep[k]) continue;  // the lost half stays where the poses left it
        EXPECT_EQ(later.pos[ids[k]].z, after.pos[ids[k]].z) << "particle " << ids[k];
    }
    const double z = world.body(0).centre.z();
    EXPECT_LT(z, 0.25);  // the lower half, heavier than water, sinks on
    coupling.Reshape({{0, std::vector<uint8_t>(ids.size() / 2, 0)}});
    EXPECT_TRUE(world.retired(0));
    for (int k = 0; k < 5; ++k) coupling.Step();
    EXPECT_EQ(world.body(0).centre.z(), z);  // out of the world
}

/// Bodies may come later (rock cut loose during a run): a coupling made with no body runs the
/// water alone, to the bit; a cube attached through Attach before the first step moves exactly
/// as one attached by the constructor; and a second body attached after steps were taken
/// leaves the first one's attachment whole (it goes on sinking) and starts moving itself.
TEST(BodyCoupling, BodiesAttachedLaterMoveAsThoseAttachedAtTheStart) {
    const BodyTankScene s = TwoCubes();
    auto body = [&](size_t k) { return BoxBody(s, k); };
    auto world = [] {
        return RigidWorld(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -9.81));
    };
    constexpr int kSteps = 40;
    // The constructor's way, the first cube only.
    RigidWorld w0 = world();
    w0.Add(body(0), DesignContact(body(0), 1.0, 9.81, 0.6));
    Simulation s0(s.config, s.particles);
    FluidCoupling c0(s0, w0, {s.boxIds[0]});
    for (int k = 0; k < kSteps; ++k) c0.Step();
    // Attached later, before the first step.
    RigidWorld w1 = world();
    Simulation s1(s.config, s.particles);
    FluidCoupling c1(s1, w1, {});
    EXPECT_EQ(s1.bodyCount(), 0);
    w1.Add(body(0), DesignContact(body(0), 1.0, 9.81, 0.6));
    c1.Attach({s.boxIds[0]});
    for (int k = 0; k < kSteps; ++k) c1.Step();
    EXPECT_EQ(w1.body(0).centre, w0.body(0).centre);
    EXPECT_EQ(s1.Snapshot().pos[s.boxIds[0][0]].z, s0.Snapshot().pos[s.boxIds[0][0]].z);
    // A second body after kSteps steps: the first goes on as before.
    const double zBefore = w1.body(0).centre.z();
    w1.Add(body(1), DesignContact(body(1), 1.0, 9.81, 0.6));
    c1.Attach({s.boxIds[1]});
    EXPECT_EQ(s1.bodyCount(), 2);
    EXPECT_THROW(c1.Attach({s.boxIds[1]}), Error);  // no new body in the world
    for (int k = 0; k < kSteps; ++k) c1.Step();
    EXPECT_LT(w1.body(0).centre.z(), zBefore);
    EXPECT_LT(w1.body(1).centre.z(), body(1).centre.z() - 0.1 * s.spacing);
    const HostParticles h = s1.Snapshot();
    EXPECT_NEAR(h.pos[s.boxIds[1][0]].z, w1.body(1).ParticlePosition(0).z(),
                1e-5);  // its particles follow it
}

/// Under `paper` a rotating body's motion is split as the paper's Eq. 3-4 split it
/// (DissolvePaperAt): Eq. 4 measures the water against the body's linear velocity, and Eq. 3
/// adds v_w = omega x r (r from the particle to the centre) to v_l's vector. A cube at rest in
/// water streaming at U along +x onto its -x face, spinning about z: on that face the half whose
/// rock turns into the stream (v_w along the approaching water's v_l) gains more, in the first
/// step, than the half turning with it: per pair |v_l x_sf + v_w|^2 = v_l^2 + v_w^2 +- 2 v_l
/// |x_sf . v_w|, the cross term's sign the half's. Measured 2.95e-5 against 1.87e-5: the v_w^2
/// part, the same on both halves (1.3e-5 of the mean, over pairs in every direction, while v_l
/// falls off with the pair's angle to the stream), dilutes the cross term's +-0.54e-5. What the
/// model fixes is the cross term's sign, so leading > trailing is the property; the ratio above
/// 1.25 is a guard on its size, set under the measured 1.58 (the still-water form this replaced
/// had a 2x guard on a different quantity: its first step in still water). Without the spin the
/// two halves gain the same (mirror images, to float summation order). Held at rest as a body
/// the cube gains exactly the energy it gains as static rock.
TEST(BodyCoupling, DissolutionSeesTheBodysRotation) {
    BodyTankScene s = SubmergedCube();
    s.config.dissolution.enabled = true;
    s.config.dissolution.model = DissolutionModel::Paper;
    const float stream = 0.2f;  // m/s along +x
    for (size_t i = 0; i < s.particles.size(); ++i)
        if (KindOf(s.particles.pos[i]) == int(ParticleKind::Fluid))
            s.particles.vel[i] = {stream, 0.0f, 0.0f, 0.0f};
    auto firstStepEnergy = [&](bool attach, float omega) {
        Simulation sim(s.config, s.particles);
        if (attach) {
            const Vec3 c = AttachCube(sim, s);
            BodyPose pose;
            pose.centre = c;
            pose.angularVelocity = {0.0f, 0.0f, omega};
            sim.SetBodyPoses({pose});
        }
        sim.Step();
        return sim.Snapshot().energy;
    };
    const std::vector<float> rock = firstStepEnergy(false, 0.0f);
    const std::vector<float> still = firstStepEnergy(true, 0.0f);
    const std::vector<float> spun = firstStepEnergy(true, 2.0f);
    const Box& b = s.boxes[0];
    const Vec3 c = 0.5f * (b.lo + b.hi);
    const float a = 0.5f * (b.hi.x - b.lo.x) - 0.5f * s.spacing;
    double leading = 0.0, trailing = 0.0, stillPlus = 0.0, stillMinus = 0.0;
    int faceParticles = 0;
    for (uint32_t id : s.boxIds[0]) {
        EXPECT_EQ(still[id], rock[id]) << "particle " << id;  // bit for bit
        const Vec3 o = Xyz(s.particles.pos[id]) - c;
        // The upstream face x = -a, its edges left out; there the rock moves along -x (into
        // the stream) at omega o.y: the leading half is o.y > 0.
        const bool upstream = std::fabs(o.x + a) < 1e-4f && std::fabs(o.y) < a - 1e-4f;
        if (!upstream || std::fabs(o.y) < 1e-6f) continue;
        ++faceParticles;
        (o.y > 0.0f ? leading : trailing) += spun[id];
        (o.y > 0.0f ? stillPlus : stillMinus) += still[id];
    }
    std::printf(
        "%d upstream face particles: spun, the leading half %.4g, the trailing %.4g; "
        "held still %.4g and %.4g\n",
        faceParticles, leading, trailing, stillPlus, stillMinus);
    ASSERT_GT(faceParticles, 0);
    EXPECT_GT(leading, trailing);         // the cross term's sign
    EXPECT_GT(leading, 1.25 * trailing);  // a guard on its size
    EXPECT_NEAR(stillPlus, stillMinus, 1e-3 * stillMinus);
}

TEST(BodyCoupling, RefusesDfsphAndMalformedBodies) {
    BodyTankScene s = SubmergedCube();
    const std::vector<uint32_t>& cube = s.boxIds[0];
    const std::vector<int32_t> zero(cube.size(), 0);
    const std::vector<Vec4> offsets(cube.size());
    {
        Simulation sim(s.config, s.particles);
        test::ExpectError([&] { sim.AttachBodies({0}, {0}, {Vec4{}}, 1); }, "rigid bodies",
                          "is not solid");  // particle 0 is water
        test::ExpectError([&] { sim.AttachBodies(cube, zero, {Vec4{}}, 1); }, "rigid bodies",
                          "one body and one offset");
        test::ExpectError([&] { sim.AttachBodies(cube, zero, offsets, 0); }, "rigid bodies",
                          "no new body");
        test::ExpectError(
            [&] { sim.AttachBodies(cube, std::vector<int32_t>(cube.size(), 1), offsets, 1); },
            "rigid bodies", "outside the new [0, 1)");
        std::vector<uint32_t> twice = cube;
        twice.back() = twice.front();
        test::ExpectError([&] { sim.AttachBodies(twice, zero, offsets, 1); }, "rigid bodies",
                          "listed twice");
        ASSERT_NO_THROW(sim.AttachBodies(cube, zero, offsets, 1));
        test::ExpectError([&] { sim.AttachBodies(cube, zero, offsets, 1); }, "rigid bodies",
                          "no new body");  // a second call must bring a new body
    }
    s.config.sph.solver = PressureSolver::Dfsph;
    Simulation sim(s.config, s.particles);
    test::ExpectError([&] { sim.AttachBodies(cube, zero, offsets, 1); }, "rigid bodies", "wcsph");
}

}  // namespace
}  // namespace strata

// Driving forces (current governor, waves, river recycling) and the stability stops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cuda/simulation.h"
#include "cuda/step_functions.h"
#include "src/common/error.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

TEST(DrivingForces, CurrentPushesOnlyInsideItsRegionAndBelowItsSpeed) {
    DrivingForces f;
    f.current.enabled = true;
    f.current.region = Box{{0, 0, 0}, {1, 1, 1}};
    f.current.acceleration = {0.5f, 0, 0};
    f.current.targetSpeed = 1.0f;
    EXPECT_FLOAT_EQ(DrivingAcceleration({0.5f, 0.5f, 0.5f}, {0, 0, 0}, 0, f).x, 0.5f);
    EXPECT_FLOAT_EQ(DrivingAcceleration({0.5f, 0.5f, 0.5f}, {1.2f, 0, 0}, 0, f).x, 0.0f);
    EXPECT_FLOAT_EQ(DrivingAcceleration({2.0f, 0.5f, 0.5f}, {0, 0, 0}, 0, f).x, 0.0f);
}

TEST(DrivingForces, WavesOscillateWithTheirPeriodAndAmplitude) {
    DrivingForces f;
    f.waves.enabled = true;
    f.waves.region = Box{{-10, -10, -10}, {10, 10, 10}};
    f.waves.direction = {0, 1, 0};
    f.waves.amplitude = 2.0f;
    f.waves.period = 4.0f;
    EXPECT_NEAR(DrivingAcceleration({0, 0, 0}, {0, 0, 0}, 1.0f, f).y, 2.0f, 1e-5f);
    EXPECT_NEAR(DrivingAcceleration({0, 0, 0}, {0, 0, 0}, 3.0f, f).y, -2.0f, 1e-5f);
    EXPECT_NEAR(DrivingAcceleration({0, 0, 0}, {0, 0, 0}, 4.0f, f).y, 0.0f, 1e-4f);
}

// With a quadrature direction the acceleration keeps its magnitude and turns through the plane
// of the two directions once per period: A (sin(2 pi t / T) d + cos(2 pi t / T) q).
TEST(DrivingForces, WavesWithAQuadratureTurnAtConstantMagnitude) {
    DrivingForces f;
    f.waves.enabled = true;
    f.waves.region = Box{{-10, -10, -10}, {10, 10, 10}};
    f.waves.direction = {1, 0, 0};
    f.waves.quadrature = {0, 0, 1};
    f.waves.amplitude = 2.0f;
    f.waves.period = 4.0f;
    for (float t : {0.0f, 0.3f, 1.0f, 2.5f, 3.7f}) {
        const Vec3 a = DrivingAcceleration({0, 0, 0}, {0, 0, 0}, t, f);
        EXPECT_NEAR(std::sqrt(Norm2(a)), 2.0f, 1e-5f) << "t = " << t;
        EXPECT_EQ(a.y, 0.0f);
    }
    EXPECT_NEAR(DrivingAcceleration({0, 0, 0}, {0, 0, 0}, 0.0f, f).z, 2.0f, 1e-5f);
    EXPECT_NEAR(DrivingAcceleration({0, 0, 0}, {0, 0, 0}, 1.0f, f).x, 2.0f, 1e-5f);
    EXPECT_NEAR(DrivingAcceleration({0, 0, 0}, {0, 0, 0}, 2.0f, f).z, -2.0f, 1e-4f);
}

TEST(DrivingForces, RiverRecyclesOutflowToInflowWithTheInflowVelocity) {
    Vec4 pos{9.95f, 0.5f, 0.5f, 0.0f}, vel{1.0f, 0.2f, 0, 0}, acc{0, 0, 0, 0};
    ParticleView p{};
    p.n = 1;
    p.pos = &pos;
    p.vel = &vel;
    p.acc = &acc;
    StepConstants c{};
    c.domain = Box{{0, 0, 0}, {10, 1, 1}};
    c.forces.river.enabled = true;
    c.forces.river.axis = 0;
    c.forces.river.inflowPlane = 0.5f;
    c.forces.river.outflowPlane = 9.9f;
    c.forces.river.inflowVelocity = {0.8f, 0, 0};
    int clamped = 0;
    IntegrateAt(0, p, c, 0.1f, &clamped);  // x = 9.95 + 0.1 = 10.05 > 9.9: back by 9.4
    EXPECT_NEAR(pos.x, 10.05f - 9.4f, 1e-5f);
    EXPECT_FLOAT_EQ(vel.x, 0.8f);
    EXPECT_FLOAT_EQ(vel.y, 0.0f);
    EXPECT_EQ(clamped, 0);  // recycled, not clamped
}

/// Water filling a box periodic on all three axes, driven by the turning acceleration of
/// `validate shapes` (Stirring::Rotating): with no solid to hold it, the whole body of water
/// moves as one, v(t) = U (-cos(w t) a + sin(w t) b) from v(0) = -U a, and wraps across every
/// face without a particle being clamped. The kick takes a(t) at the start of each step, which
/// lags the velocity's phase by w dt / 2: dt is held at 1/1000 of a turn for a 0.3 % error.
TEST(DrivingForces, TurningAccelerationTurnsAPeriodicBodyOfWater) {
    // Excursion U / w = 0.08 m: every particle crosses the faces its lattice site is near.
    const float d = 0.05f, speed = 0.5f, period = 1.0f, w = 6.28318531f / period;
    const Box domain{{0, 0, 0}, {0.4f, 0.4f, 0.4f}};
    const Vec3 a{0.70710678f, -0.70710678f, 0.0f}, b{0.40824829f, 0.40824829f, -0.81649658f};
    HostParticles p;
    AddLattice(p, domain, d, ParticleKind::Fluid);
    for (Vec4& v : p.vel) v = {-speed * a.x, -speed * a.y, -speed * a.z, 0};
    SimulationConfig c;
    c.sph = MakeSphParams(d, speed, domain);
    c.sph.periodicX = c.sph.periodicY = c.sph.periodicZ = true;
    c.sph.gravity = {0, 0, 0};
    c.sph.dtMax = 1e-3f;
    c.dissolution.enabled = false;
    c.forces.waves = {true, {{-1, -1, -1}, {1, 1, 1}}, a, b, w * speed, period};
    Simulation sim(c, p);
    sim.AdvanceTo(1.5);  // 1.5 turns: displaced by 2 U b / w, 0.065 m or more along each axis
    EXPECT_EQ(sim.stats().clampedAtDomain, 0);
    const HostParticles out = sim.Snapshot();
    Vec3 mean{0, 0, 0};
    int wrapped[3] = {0, 0, 0};  // particles now across the domain from where they started
    for (size_t i = 0; i < out.size(); ++i) {
        mean += (1.0f / float(out.size())) * Xyz(out.vel[i]);
        EXPECT_TRUE(domain.Contains(Xyz(out.pos[i]))) << "particle " << i << " left the domain";
        const Vec3 moved = Xyz(out.pos[i]) - Xyz(p.pos[i]);
        wrapped[0] += std::fabs(moved.x) > 0.2f;
        wrapped[1] += std::fabs(moved.y) > 0.2f;
        wrapped[2] += std::fabs(moved.z) > 0.2f;
    }
    for (int axis = 0; axis < 3; ++axis) EXPECT_GT(wrapped[axis], 0) << "axis " << axis;
    const float t = float(sim.time());
    const Vec3 expected = (-speed * std::cos(w * t)) * a + (speed * std::sin(w * t)) * b;
    EXPECT_NEAR(std::sqrt(Norm2(mean - expected)), 0.0f, 0.01f * speed)
        << sim.stats().steps << " steps: mean velocity " << mean.x << " " << mean.y << " " << mean.z
        << " at t = " << t;
}

/// Water thrown at a face of the domain that has no wall is held on the face, never lost, and
/// every such particle-step is counted (the run reports it).
TEST(Stability, WaterLeavingTheDomainIsCountedNotLost) {
    const float d = 0.05f;
    const Box domain{{0, 0, 0}, {1.0f, 0.4f, 1.0f}};
    HostParticles p;
    AddLattice(p, Box{{0.5f, 0, 0}, {0.9f, 0.4f, 0.3f}}, d, ParticleKind::Fluid);
    for (Vec4& v : p.vel) v = {3.0f, 0, 0, 0};  // towards x = 1, where there is no wall
    WallFaces faces;
    faces.yLo = faces.yHi = faces.xHi = false;
    AddBoxWalls(p, domain, d, 2, faces);
    SimulationConfig c;
    c.sph = MakeSphParams(d, 3.0f, domain);
    c.sph.periodicY = true;
    c.dissolution.enabled = false;
    Simulation sim(c, p);
    sim.AdvanceTo(0.3);
    EXPECT_GT(sim.stats().clampedAtDomain, 0);
    const HostParticles out = sim.Snapshot();
    size_t fluid = 0;
    for (const Vec4& x : out.pos) {
        if (KindOf(x) != int(ParticleKind::Fluid)) continue;
        ++fluid;
        EXPECT_LE(x.x, domain.hi.x);
    }
    EXPECT_EQ(fluid, sim.fluidCount());
}

/// A small quasi-2-D dam break (periodic in y) for the stability checks.
SimulationConfig SmallDamBreak(HostParticles& p) {
    const float d = 0.05f;
    const Box domain{{0, 0, 0}, {1.0f, 0.4f, 1.0f}};
    AddLattice(p, Box{{0, 0, 0}, {0.3f, 0.4f, 0.6f}}, d, ParticleKind::Fluid);
    WallFaces faces;
    faces.yLo = faces.yHi = false;
    AddBoxWalls(p, domain, d, 2, faces);
    SimulationConfig c;
    c.sph = MakeSphParams(d, 3.0f, domain);
    c.sph.periodicY = true;
    return c;
}

/// A dam break whose runaway limit is set absurdly low must stop with a message naming the
/// step and the particle counts, not return garbage.
TEST(Stability, RunawayVelocityStopsTheRunWithAMessage) {
    HostParticles p;
    SimulationConfig c = SmallDamBreak(p);
    c.sph.runawaySpeed = 0.5f;
    Simulation sim(c, p);
    try {
        sim.AdvanceTo(1.0);
        FAIL() << "no runaway detected";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("runaway velocity"), std::string::npos) << m;
        EXPECT_NE(m.find("step "), std::string::npos) << m;
        EXPECT_NE(m.find("fluid"), std::string::npos) << m;
    }
}

TEST(Stability, NonFiniteInputIsRefusedBeforeAllocating) {
    HostParticles p;
    p.Add({0, 0, 0}, ParticleKind::Fluid);
    p.Add({NAN, 0, 0}, ParticleKind::Fluid);
    SimulationConfig c;
    c.sph = MakeSphParams(0.1f, 1.0f, Box{{-1, -1, -1}, {1, 1, 1}});
    EXPECT_THROW(Simulation(c, p), Error);
}

TEST(Stability, SceneTooLargeForMemoryIsRefused) {
    HostParticles p;
    AddLattice(p, Box{{0, 0, 0}, {1, 1, 1}}, 0.1f, ParticleKind::Fluid);
    SimulationConfig c;
    c.sph = MakeSphParams(0.1f, 1.0f, Box{{0, 0, 0}, {1, 1, 1}});
    c.memoryLimitBytes = 1024;
    try {
        Simulation sim(c, p);
        FAIL() << "not refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
    }
}

/// The first step's adaptive dt of the scene `particles`.
float FirstStepDt(const SimulationConfig& config, const HostParticles& particles) {
    Simulation sim(config, particles);
    sim.Step();
    return sim.stats().lastDt;
}

/// The WCSPH step follows the fastest particle, dt = C h / (c0 + vmax): one fluid particle
/// moving at the speed of sound halves the step the water takes at rest, and a slower one
/// shortens it less.
TEST(Stability, AdaptiveTimeStepShrinksWhenAParticleIsFast) {
    HostParticles p;
    const SimulationConfig c = SmallDamBreak(p);
    const float atRest = FirstStepDt(c, p);
    const size_t fluid =
        size_t(std::find_if(p.pos.begin(), p.pos.end(),
                            [](const Vec4& x) { return KindOf(x) == int(ParticleKind::Fluid); }) -
               p.pos.begin());
    ASSERT_LT(fluid, p.pos.size());
    p.vel[fluid] = {c.sph.soundSpeed, 0, 0, 0};
    const float atSoundSpeed = FirstStepDt(c, p);
    p.vel[fluid] = {0, 0.25f * c.sph.soundSpeed, 0, 0};
    const float atQuarter = FirstStepDt(c, p);
    EXPECT_NEAR(atSoundSpeed / atRest, 0.5f, 1e-4f) << atRest << " s at rest";
    EXPECT_NEAR(atQuarter / atRest, 0.8f, 1e-4f) << atRest << " s at rest";
}

}  // namespace
}  // namespace strata

// The `surface` dissolution model on scenes whose answer is known: a flat rock face under water
// moving uniformly recedes at Z exp(-E0 / e) at any solute spacing (the coarea weight sums to
// the face's area), the rate follows the Arrhenius factor, and a lone grain still dissolves.
#include <gtest/gtest.h>

#include <cmath>

#include "cuda/simulation.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

constexpr float kSpacing = 0.1f;  // fluid spacing d
constexpr float kSpeed = 0.6f;    // m/s, uniform along x
constexpr float kRate = 0.2f;     // Z (m/s)

/// A periodic slab: rock below z = 0 (3 support radii deep, at solute spacing d / refinement),
/// water above it moving at kSpeed, a lid on top.
struct FlatFace {
    SimulationConfig config;
    HostParticles particles;
    float area = 0.0f;  ///< the face's area (m^2)
};

FlatFace MakeFlatFace(int refinement, float activation) {
    const float d = kSpacing, ds = d / float(refinement), h = 2.0f * d;
    const float side = 8.0f * d, depth = 3.0f * h;
    const Box water{{0, 0, 0}, {side, side, 5.0f * d}};
    FlatFace f;
    AddLattice(f.particles, {{0, 0, -depth}, {side, side, 0}}, ds, ParticleKind::Solute, 0,
               activation);
    AddLattice(f.particles, water, d, ParticleKind::Fluid);
    for (size_t i = 0; i < f.particles.size(); ++i)
        if (KindOf(f.particles.pos[i]) == int(ParticleKind::Fluid))
            f.particles.vel[i] = {kSpeed, 0, 0, 0};
    WallFaces faces;
    faces.xLo = faces.xHi = faces.yLo = faces.yHi = faces.zLo = false;
    faces.zHi = true;
    AddBoxWalls(f.particles, water, d, 2, faces);
    f.config.sph = MakeSphParams(d, 1.0f, {{0, 0, -depth}, water.hi});
    f.config.sph.periodicX = f.config.sph.periodicY = true;
    f.config.sph.gravity = {0, 0, 0};
    f.config.dissolution.soluteSpacing = ds;
    f.config.dissolution.rate = kRate;
    f.area = side * side;
    return f;
}

/// The face's recession speed over one step: removed volume / (dt * area), after the water has
/// settled against the rock for 0.1 s (two sound crossings of the slab): on the lattice start,
/// a finer solute's kernel sum meets the water's coarser one with a 3 % density excess at the
/// face, which the water relaxes in its first few steps.
double FirstStepRecession(int refinement, float activation, float faceFilter = 0.0f) {
    FlatFace f = MakeFlatFace(refinement, activation);
    if (faceFilter > 0.0f) f.config.dissolution.faceFilter = MakeKernelConstants(faceFilter);
    SimulationConfig settle = f.config;
    settle.dissolution.enabled = false;
    Simulation relax(settle, f.particles);
    relax.AdvanceTo(0.1);
    f.particles = relax.Snapshot();
    Simulation sim(f.config, f.particles);
    const double before = sim.SoluteVolume();
    sim.Step();
    return (before - sim.SoluteVolume()) / (sim.stats().lastDt * f.area);
}

TEST(SurfaceModel, FlatFaceRecedesAtTheArrheniusSpeedAtAnySoluteSpacing) {
    const float e0 = 0.1f;
    const double expected = kRate * std::exp(-e0 / (0.5 * kSpeed * kSpeed));
    for (int refinement : {1, 2, 4}) {
        const double w = FirstStepRecession(refinement, e0);
        // The coarea sum of a lattice face is 1.02, 1.00 and 1.00 x the face's area (computed);
        // measured here: 1.02, 0.985 and 0.99 x the expected speed.
        EXPECT_NEAR(w / expected, 1.0, 0.03) << "solute spacing d/" << refinement;
    }
}

TEST(SurfaceModel, RateFollowsTheArrheniusFactor) {
    const double e = 0.5 * kSpeed * kSpeed;
    const double soft = FirstStepRecession(1, 0.05f), hard = FirstStepRecession(1, 0.2f);
    EXPECT_NEAR(hard / soft, std::exp(-(0.2 - 0.05) / e), 1e-3);
}

TEST(SurfaceModel, FaceFilterMeasuresAUniformFlowAtAnySoluteSpacing) {
    // A filter three kernels wide is normalised like the kernel: the same uniform flow, the
    // same recession speed (its radius spans most of the 8 d periodic slab and its depth).
    const float e0 = 0.1f;
    const double expected = kRate * std::exp(-e0 / (0.5 * kSpeed * kSpeed));
    for (int refinement : {1, 2, 4}) {
        const double w = FirstStepRecession(refinement, e0, 6.0f * kSpacing);
        EXPECT_NEAR(w / expected, 1.0, 0.03) << "solute spacing d/" << refinement;
    }
}

TEST(SurfaceModel, FaceFilterReachesTheFasterWaterAwayFromTheFace) {
    // Water sheared over the face, u = U z / H: the kernel sees the slow layer within 2 d of the
    // rock, a filter of radius 6 d the faster water above it, so the face recedes faster.
    auto recession = [](float faceFilter) {
        FlatFace f = MakeFlatFace(1, 0.1f);
        const float top = 5.0f * kSpacing;
        for (size_t i = 0; i < f.particles.size(); ++i)
            if (KindOf(f.particles.pos[i]) == int(ParticleKind::Fluid))
                f.particles.vel[i] = {2.0f * kSpeed * f.particles.pos[i].z / top, 0, 0, 0};
        if (faceFilter > 0.0f) f.config.dissolution.faceFilter = MakeKernelConstants(faceFilter);
        Simulation sim(f.config, f.particles);
        const double before = sim.SoluteVolume();
        sim.Step();
        return before - sim.SoluteVolume();
    };
    const double kernel = recession(0.0f), wide = recession(6.0f * kSpacing);
    EXPECT_GT(wide, 1.5 * kernel) << "kernel " << kernel << " m^3, filter " << wide << " m^3";
}

TEST(SurfaceModel, ALoneGrainInWaterDissolves) {
    // Water on every side cancels the colour gradient at the grain: the floor 2 c_f / h must
    // still give it a rate.
    const float d = kSpacing;
    const Box water{{0, 0, 0}, {8 * d, 8 * d, 8 * d}};
    HostParticles p;
    p.Add({4 * d, 4 * d, 4 * d}, ParticleKind::Solute, 0, 0.0f);
    AddLattice(p, water, d, ParticleKind::Fluid, -1, 0.0f, [&](Vec3 x) {
        return Norm2(x - Vec3{4 * d, 4 * d, 4 * d}) > 0.25f * d * d;
    });
    WallFaces faces;
    faces.zHi = true;
    AddBoxWalls(p, water, d, 2, faces);
    SimulationConfig config;
    config.sph = MakeSphParams(d, 1.0f, water);
    config.sph.gravity = {0, 0, 0};
    config.dissolution.soluteSpacing = d;
    config.dissolution.rate = kRate;
    Simulation sim(config, p);
    const double before = sim.SoluteVolume();
    sim.Step();
    EXPECT_GT(before - sim.SoluteVolume(), 0.0);
}

}  // namespace
}  // namespace strata

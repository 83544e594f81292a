// Loose rock in an erode run: the ground it lands on, and a stack whose top the waves cut loose.
#include "src/erode/loose_rock.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cuda/rock_components.h"
#include "src/erode/erode_run.h"

namespace strata {
namespace {

namespace fs = std::filesystem;

HostParticles RockAt(const std::vector<Vec3>& points) {
    HostParticles p;
    for (const Vec3& x : points) p.Add(x, ParticleKind::Solute, 0, 1.0f);
    return p;
}

/// A 3 x 1 x 4 lattice (d = 1, bottom at z = -1). Column 0: rock up to z = 1; column 1 up to
/// z = 3, its particle at z = 0.5 dissolved and the one at 1.5 a body's (an overhang at 2.5
/// above them); column 2: no rock sampled below its surface at z = 2 (rock out of the water's
/// reach stays solid).
TEST(LooseRock, TheGroundIsTheRockLeftWithoutTheBodies) {
    RockLattice L;
    L.nx = 3;
    L.ny = 1;
    L.nz = 4;
    L.spacing = 1.0;
    L.zLow = -1.0;
    L.surface = {1.0f, 3.0f, 2.0f};
    HostParticles now = RockAt({{1.5f, 0.5f, 0.5f}, {1.5f, 0.5f, 1.5f}, {1.5f, 0.5f, 2.5f}});
    now.dissolvedAt[0] = 0.5f;
    L.voxelOfParticle = {int(L.Voxel(1, 0, 1)), int(L.Voxel(1, 0, 2)), int(L.Voxel(1, 0, 3))};
    const auto ground = TerrainGround(L, now, {-1, 0, -1});
    EXPECT_TRUE(ground->Solid(0, 0, 1));
    EXPECT_FALSE(ground->Solid(0, 0, 2));
    EXPECT_FALSE(ground->Solid(1, 0, 1));  // dissolved
    EXPECT_FALSE(ground->Solid(1, 0, 2));  // the body's
    EXPECT_TRUE(ground->Solid(1, 0, 3));   // the overhang
    EXPECT_TRUE(ground->Solid(2, 0, 2));   // not sampled: still rock
    EXPECT_TRUE(ground->Solid(-1, 0, 3));  // the domain's side
    // A body particle resting in column 1 on its floor voxel (z = -0.5): touching, pushed up.
    const GroundContact rest = ground->Touch({1.5, 0.5, 0.45}, 0.5);
    EXPECT_NEAR(rest.penetration, 0.05, 1e-12);
    EXPECT_TRUE(rest.normal.isApprox(Eigen::Vector3d::UnitZ()));
    // Against column 0's rock (its top voxel at x = 0.5, z = 0.5, 0.9 away; every other solid
    // voxel farther than d): pushed along +x by the 0.1 overlap.
    const GroundContact side = ground->Touch({1.4, 0.5, 0.5}, 0.5);
    EXPECT_NEAR(side.penetration, 0.1, 1e-12);
    EXPECT_TRUE(side.normal.isApprox(Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(ground->Height(0.5, 0.5), 1.0, 1e-12);
}

TEST(LooseRock, TheSummaryListsTheLargestBodiesFirst) {
    std::vector<LooseBody> bodies(2);
    bodies[0].particles = 1;
    bodies[0].volume = 0.027;
    bodies[1].particles = 300;
    bodies[1].remaining = 290;
    bodies[1].volume = 8.1;
    bodies[1].start = {6, 6, 5};
    bodies[1].centre = {7, 6, 3};
    bodies[0].restingSince = 6.0;  // moving at the end
    bodies[1].restingSince = 4.5;
    const std::string text = LooseBodiesText(bodies, 6.0);
    EXPECT_NE(text.find("rigid bodies: 2 piece(s) moved, 8.127 m^3; the farthest fell 2.000 m"),
              std::string::npos)
        << text;
    EXPECT_LT(text.find("body 2:"), text.find("body 1:")) << text;
    EXPECT_NE(text.find("(300 particles, 290 left)"), std::string::npos) << text;
    EXPECT_NE(text.find("at rest since t = 4.500 s"), std::string::npos) << text;
    EXPECT_NE(text.find("still moving"), std::string::npos) << text;
}

/// toppling-stack, coarse and with a softer waist so its top comes loose early: the top is one
/// rigid body that falls onto the footing or the seabed, never into the rock nor out of the
/// domain, and the outputs show it where it lies (its voxels there, the old ones empty).
TEST(LooseRock, TheStacksTopFallsAsOneBodyAndLiesWhereItLanded) {
    const fs::path dir = fs::temp_directory_path() / "strata_loose_rock_test";
    fs::remove_all(dir);
    ErodeOptions o;
    o.output = (dir / "out").string();
    o.preset = "toppling-stack";
    o.device = "cpu";
    o.overrides = {"sim.spacing=0.4", "sim.duration=10", "layers[1].activation_energy=0.1"};
    const ErodeSummary s = RunErode(o, {}, {});
    std::printf("%s", LooseBodiesText(s.bodies, s.steps.time).c_str());
    ASSERT_FALSE(s.bodies.empty());
    const LooseBody& top = *std::max_element(
        s.bodies.begin(), s.bodies.end(),
        [](const LooseBody& a, const LooseBody& b) { return a.particles < b.particles; });
    const double d = 0.4;
    // The cap alone is 2.4 m across and 1.7 m high: tens of particles at 0.4 m.
    EXPECT_GE(top.particles, 30u);
    EXPECT_LT(top.releasedAt, 8.0);
    EXPECT_GT(top.start.z() - top.centre.z(), 2.0 * d);  // it fell
    EXPECT_LT(top.deepest, 0.5 * d);                     // never into the rock
    EXPECT_GT(top.centre.x(), 0.0);
    EXPECT_LT(top.centre.x(), 12.0);
    EXPECT_GT(top.centre.y(), 0.0);
    EXPECT_LT(top.centre.y(), 12.0);
    EXPECT_GT(top.centre.z(), 1.0);  // above the seabed
    EXPECT_GT(s.eroded.movedParticles, top.remaining / 2);
    EXPECT_EQ(s.eroded.movedOutside, 0u);
    EXPECT_NE(s.Text().find("rigid bodies: "), std::string::npos);
}

}  // namespace
}  // namespace strata

// Loose rock in an erode run: the ground it lands on, and a stack whose top the waves cut loose.
#include "src/erode/loose_rock.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cuda/rock_components.h"
#include "src/erode/erode_run.h"

namespace strata {
namespace {

namespace fs = std::filesystem;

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
    L.voxelOfParticle = {int(L.Voxel(1, 0, 1)), int(L.Voxel(1, 0, 2)), int(L.Voxel(1, 0, 3))};
    // Particles 0-2 in column 1 at z = 0.5, 1.5, 2.5: rock left by id, and the body of each.
    const auto ground = TerrainGround(L, {0, 1, 1}, {-1, 0, -1});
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

/// Rest is judged by where a body's points go, not by its speed at an instant: a creep of
/// d / 7 per second is still moving, contact chatter of 0.1 mm at 160 Hz is at rest, and a turn
/// counts at the body's radius.
TEST(LooseRock, ABodyRestsOnlyWhereNoPointMovesAwayFromItsEnd) {
    const double d = 0.3, tolerance = kRestTolerance * d;
    std::vector<TrackPose> creep, chatter, turn;
    for (int k = 0; k <= 200; ++k) {
        const double t = k * kTrackInterval;
        creep.push_back({t, {0.045 * t, 0.0, 0.0}, Eigen::Quaterniond::Identity()});
        const double z = t < 3.0 ? 5.0 - t : 2.0 + 1e-4 * std::sin(1000.0 * t);
        chatter.push_back({t, {0.0, 0.0, z}, Eigen::Quaterniond::Identity()});
        turn.push_back(
            {t, Eigen::Vector3d::Zero(),
             Eigen::Quaterniond(Eigen::AngleAxisd(0.011 * t, Eigen::Vector3d::UnitZ()))});
    }
    // Creep: 0.03 m is 0.67 s from the end (the first sample within it: 9.35 s), inside the
    // 1 s window.
    EXPECT_NEAR(SettledSince(creep, 1.0, tolerance), 9.35, 1e-9);
    // Chatter: settled from the first sample after the fall (z = 2 at t = 3).
    EXPECT_NEAR(SettledSince(chatter, 1.0, tolerance), 3.0, 1e-9);
    // A turn of 0.011 rad/s at radius 1 m: 0.03 m is 2.73 s from the end (first sample within:
    // 7.3 s); at radius 0.1 m the whole track stays within 0.011 m.
    EXPECT_NEAR(SettledSince(turn, 1.0, tolerance), 7.3, 1e-9);
    EXPECT_NEAR(SettledSince(turn, 0.1, tolerance), 0.0, 1e-12);

    std::vector<LooseBody> bodies(2);
    bodies[0].restingSince = SettledSince(creep, 1.0, tolerance);
    bodies[1].restingSince = SettledSince(chatter, 1.0, tolerance);
    const std::string text = LooseBodiesText(bodies, 10.0);
    EXPECT_NE(
        text.find("still moving (a point moved more than 0.100 spacings in the last 1.000 s)"),
        std::string::npos)
        << text;
    EXPECT_NE(text.find("at rest since t = 3.000 s"), std::string::npos) << text;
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
    // Its path, from where it came loose to where it ended, in the run's bodies.csv.
    ASSERT_GE(top.track.size(), 2u);
    EXPECT_NEAR(top.track.front().time, top.releasedAt, 1e-9);
    EXPECT_TRUE(top.track.front().centre.isApprox(top.start));
    EXPECT_NEAR(top.track.back().time, s.steps.time, 1e-9);
    EXPECT_TRUE(top.track.back().centre.isApprox(top.centre));
    const auto csv = std::find_if(s.written.begin(), s.written.end(), [](const std::string& w) {
        return w.size() > 11 && w.compare(w.size() - 11, 11, ".bodies.csv") == 0;
    });
    ASSERT_NE(csv, s.written.end());
    std::ifstream in(*csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, kBodyTrackHeader);
    size_t rows = 0;
    while (std::getline(in, line)) ++rows;
    size_t samples = 0;
    for (const LooseBody& b : s.bodies) samples += b.track.size();
    EXPECT_EQ(rows, samples);
}

}  // namespace
}  // namespace strata

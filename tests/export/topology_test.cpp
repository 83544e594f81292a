// Tests of the voxel solid's Betti numbers and of the arch (tunnel under rock) test.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "src/export/occupancy_grid.h"
#include "src/export/solid_topology.h"

namespace strata {
namespace {

// A grid of unit voxels at the origin, rock where `rock(i, j, k)` holds.
OccupancyGrid Make(int nx, int ny, int nz, const std::function<bool(int, int, int)>& rock) {
    OccupancyGrid g;
    g.nx = nx;
    g.ny = ny;
    g.nz = nz;
    g.solid.assign(g.Size(), 0);
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) g.solid[g.Index(i, j, k)] = rock(i, j, k) ? 1 : 0;
    return g;
}

bool InBox(int i, int j, int k, int x0, int x1, int y0, int y1, int z0, int z1) {
    return i >= x0 && i < x1 && j >= y0 && j < y1 && k >= z0 && k < z1;
}

double Dist(int i, int j, int k, double cx, double cy, double cz) {
    return std::sqrt((i - cx) * (i - cx) + (j - cy) * (j - cy) + (k - cz) * (k - cz));
}

// A ring in the plane of axes x and `up` (z: lying flat, y: standing up), centre c.
bool Ring(int i, int j, int k, double cx, double cy, double cz, bool flat) {
    const double R = 6, r = 2.2;
    const double a = i - cx, b = flat ? j - cy : k - cz, h = flat ? k - cz : j - cy;
    const double q = std::sqrt(a * a + b * b) - R;
    return q * q + h * h <= r * r;
}

// Slab on two pillars on a base: the opening is x [6,12) y [2,8) z [3,9).
bool Bridge(int i, int j, int k) {
    return InBox(i, j, k, 1, 17, 1, 9, 1, 3) ||                                       // base
           InBox(i, j, k, 3, 6, 2, 8, 3, 9) || InBox(i, j, k, 12, 15, 2, 8, 3, 9) ||  // pillars
           InBox(i, j, k, 3, 15, 2, 8, 9, 11);                                        // slab
}

TEST(EulerCharacteristic, SingleCubeIsOne) {
    EXPECT_EQ(EulerCharacteristic(
                  Make(3, 3, 3, [](int i, int j, int k) { return i == 1 && j == 1 && k == 1; })),
              1);
}

TEST(EulerCharacteristic, CubesSharingAVertexAreOneComponent) {
    const OccupancyGrid g = Make(4, 4, 4, [](int i, int j, int k) {
        return (i == 1 && j == 1 && k == 1) || (i == 2 && j == 2 && k == 2);
    });
    const TopologyReport t = AnalyzeTopology(g);
    EXPECT_EQ(t.euler, 1);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.tunnels, 0);
}

TEST(AnalyzeTopology, SolidBallHasNoTunnel) {
    const TopologyReport t = AnalyzeTopology(
        Make(16, 16, 16, [](int i, int j, int k) { return Dist(i, j, k, 7.5, 7.5, 7.5) <= 6; }));
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.cavities, 0);
    EXPECT_EQ(t.euler, 1);
    EXPECT_EQ(t.tunnels, 0);
    EXPECT_EQ(t.largestComponentVoxels, t.solidVoxels);
}

TEST(AnalyzeTopology, TorusHasOneTunnel) {
    const TopologyReport t = AnalyzeTopology(
        Make(20, 20, 10, [](int i, int j, int k) { return Ring(i, j, k, 9.5, 9.5, 4.5, true); }));
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.cavities, 0);
    EXPECT_EQ(t.euler, 0);
    EXPECT_EQ(t.tunnels, 1);
}

TEST(AnalyzeTopology, TwoRingsHaveTwoTunnelsAndTwoComponents) {
    const TopologyReport t = AnalyzeTopology(Make(40, 20, 10, [](int i, int j, int k) {
        return Ring(i, j, k, 9.5, 9.5, 4.5, true) || Ring(i, j, k, 29.5, 9.5, 4.5, true);
    }));
    EXPECT_EQ(t.components, 2);
    EXPECT_EQ(t.tunnels, 2);
}

TEST(AnalyzeTopology, HollowSphereHasOneCavityNoTunnel) {
    const TopologyReport t = AnalyzeTopology(Make(18, 18, 18, [](int i, int j, int k) {
        const double d = Dist(i, j, k, 8.5, 8.5, 8.5);
        return d <= 7 && d > 4;
    }));
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.cavities, 1);
    EXPECT_EQ(t.euler, 2);
    EXPECT_EQ(t.tunnels, 0);
}

TEST(AnalyzeTopology, NotchIsNoTunnel) {
    // A U-shaped block: a slot through y, open at the top.
    const OccupancyGrid g = Make(12, 12, 12, [](int i, int j, int k) {
        return InBox(i, j, k, 1, 11, 1, 11, 1, 11) && !InBox(i, j, k, 4, 7, 0, 12, 5, 12);
    });
    EXPECT_EQ(AnalyzeTopology(g).tunnels, 0);
    EXPECT_FALSE(FindArch(g).found);
}

TEST(AnalyzeTopology, CaveIsNoTunnel) {
    // A blind hole into the side of a block.
    const OccupancyGrid g = Make(12, 12, 12, [](int i, int j, int k) {
        return InBox(i, j, k, 1, 11, 1, 11, 1, 11) && !InBox(i, j, k, 4, 7, 0, 7, 4, 7);
    });
    const TopologyReport t = AnalyzeTopology(g);
    EXPECT_EQ(t.tunnels, 0);
    EXPECT_EQ(t.cavities, 0);
    EXPECT_FALSE(FindArch(g).found);
}

TEST(AnalyzeTopology, GridWithoutRock) {
    const TopologyReport t = AnalyzeTopology(Make(3, 3, 3, [](int, int, int) { return false; }));
    EXPECT_EQ(t.components, 0);
    EXPECT_EQ(t.euler, 0);
    EXPECT_EQ(t.tunnels, 0);
}

TEST(FindArch, BridgeIsAnArchWithTheOpeningUnderTheSlab) {
    OccupancyGrid g = Make(18, 10, 13, Bridge);
    g.originX = 100;
    g.originZ = -5;
    g.voxel = 0.5;
    EXPECT_EQ(AnalyzeTopology(g).tunnels, 1);
    for (int minOpening : {1, 2, 3}) {
        SCOPED_TRACE(minOpening);
        const ArchReport a = FindArch(g, minOpening);
        EXPECT_TRUE(a.found) << a.summary;
        EXPECT_EQ(a.tunnels, 1);
        EXPECT_EQ(a.openings, 1);
        EXPECT_DOUBLE_EQ(a.spanX0, 100 + 6 * 0.5);
        EXPECT_DOUBLE_EQ(a.spanX1, 100 + 12 * 0.5);
        EXPECT_DOUBLE_EQ(a.spanY0, 2 * 0.5);
        EXPECT_DOUBLE_EQ(a.spanY1, 8 * 0.5);
        EXPECT_DOUBLE_EQ(a.openingMinZ, -5 + 3 * 0.5);
        EXPECT_DOUBLE_EQ(a.openingMaxZ, -5 + 9 * 0.5);
        EXPECT_NE(a.summary.find("arch"), std::string::npos);
    }
}

TEST(FindArch, PinholeInAThinWallIsIgnoredAtMinOpeningTwo) {
    // A one-voxel-thick wall standing on a base, pierced by a single voxel.
    const OccupancyGrid g = Make(20, 10, 14, [](int i, int j, int k) {
        const bool wall = InBox(i, j, k, 2, 18, 5, 6, 3, 12) && !(i == 10 && k == 7);
        return InBox(i, j, k, 1, 19, 1, 9, 1, 3) || wall;
    });
    EXPECT_EQ(AnalyzeTopology(g).tunnels, 1);
    const ArchReport fine = FindArch(g, 1);
    EXPECT_TRUE(fine.found) << fine.summary;
    EXPECT_DOUBLE_EQ(fine.spanX0, 10);
    EXPECT_DOUBLE_EQ(fine.openingMinZ, 7);
    const ArchReport coarse = FindArch(g, 2);
    EXPECT_FALSE(coarse.found) << coarse.summary;
    EXPECT_EQ(coarse.tunnels, 0);
}

TEST(FindArch, TwoVoxelHoleSurvivesMinOpeningTwoButNotThree) {
    const OccupancyGrid g = Make(20, 10, 14, [](int i, int j, int k) {
        const bool wall = InBox(i, j, k, 2, 18, 4, 6, 3, 12) && !InBox(i, j, k, 9, 11, 0, 10, 6, 8);
        return InBox(i, j, k, 1, 19, 1, 9, 1, 3) || wall;
    });
    EXPECT_TRUE(FindArch(g, 2).found);
    EXPECT_FALSE(FindArch(g, 3).found);
}

TEST(FindArch, FlatRingHasATunnelButNoOpeningUnderRock) {
    // The ring's hole is a vertical shaft open to the sky, not an arch.
    const ArchReport a = FindArch(
        Make(20, 20, 10, [](int i, int j, int k) { return Ring(i, j, k, 9.5, 9.5, 4.5, true); }),
        1);
    EXPECT_EQ(a.tunnels, 1);
    EXPECT_EQ(a.openings, 0);
    EXPECT_FALSE(a.found) << a.summary;
}

TEST(FindArch, StandingRingIsAnArch) {
    const ArchReport a = FindArch(
        Make(20, 10, 20, [](int i, int j, int k) { return Ring(i, j, k, 9.5, 4.5, 9.5, false); }),
        1);
    EXPECT_TRUE(a.found) << a.summary;
    EXPECT_EQ(a.tunnels, 1);
}

TEST(FindArch, OnlyTheLargestComponentCounts) {
    // A big solid block next to a small standing ring: the ring's tunnel is not the headland's.
    const ArchReport a = FindArch(Make(44, 12, 22, [](int i, int j, int k) {
        return InBox(i, j, k, 1, 20, 1, 11, 1, 21) || Ring(i, j, k, 31.5, 5.5, 10.5, false);
    }));
    EXPECT_EQ(a.tunnels, 0);
    EXPECT_FALSE(a.found);
}

TEST(CloseOpenings, FillsOnlyNarrowGaps) {
    const OccupancyGrid g =
        Make(12, 4, 4, [](int i, int, int) { return i != 3 && i != 6 && i != 7; });
    const OccupancyGrid c = CloseOpenings(g, 2);
    EXPECT_EQ(c.nx, 16);
    EXPECT_DOUBLE_EQ(c.originX, -2);
    // The 1-wide gap at x = 3 fills, the 2-wide gap at x = 6, 7 stays open.
    EXPECT_TRUE(c.At(3 + 2, 3, 3));
    EXPECT_FALSE(c.At(6 + 2, 3, 3));
    EXPECT_FALSE(c.At(7 + 2, 3, 3));
    EXPECT_TRUE(c.At(8 + 2, 3, 3));
    EXPECT_FALSE(c.At(0, 0, 0));
}

TEST(VoxelizeParticles, LatticePointsSitAtVoxelCentresWithPadding) {
    std::vector<std::array<float, 3>> pts;
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 4; ++i) pts.push_back({10 + 0.5f * i, -3 + 0.5f * j, 0.5f * k});
    const OccupancyGrid g = VoxelizeParticles(pts, 0.5);
    EXPECT_EQ(g.nx, 6);
    EXPECT_EQ(g.ny, 4);
    EXPECT_EQ(g.nz, 5);
    EXPECT_DOUBLE_EQ(g.originX, 10 - 0.75);
    EXPECT_DOUBLE_EQ(g.originZ, -0.75);
    int count = 0;
    for (uint8_t v : g.solid) count += v;
    EXPECT_EQ(count, 24);
    EXPECT_TRUE(g.At(1, 1, 1));
    EXPECT_FALSE(g.At(0, 1, 1));
    EXPECT_FALSE(g.At(5, 2, 3));
    EXPECT_TRUE(VoxelizeParticles({}, 1.0).solid.empty());
}

TEST(VoxelizeParticles, BridgeParticlesMakeAnArch) {
    std::vector<std::array<float, 3>> pts;
    for (int k = 0; k < 13; ++k)
        for (int j = 0; j < 10; ++j)
            for (int i = 0; i < 18; ++i)
                if (Bridge(i, j, k)) pts.push_back({0.25f * i + 7, 0.25f * j, 0.25f * k + 30});
    const ArchReport a = FindArch(VoxelizeParticles(pts, 0.25));
    EXPECT_TRUE(a.found) << a.summary;
    // Voxel faces lie half a spacing either side of the particle centres.
    EXPECT_NEAR(a.spanX0, 7 + 0.25 * 6 - 0.125, 1e-5);
    EXPECT_NEAR(a.openingMaxZ, 30 + 0.25 * 9 - 0.125, 1e-5);
}

TEST(AnalyzeTopology, LargeTerrainIsFast) {
    // 400 x 400 x 200 voxels: rolling terrain with a standing arch on it.
    const OccupancyGrid g = Make(400, 400, 200, [](int i, int j, int k) {
        const double ground = 60 + 20 * std::sin(i * 0.03) * std::cos(j * 0.02);
        if (k >= 1 && k < ground) return true;
        if (!InBox(i, j, k, 150, 250, 180, 220, 0, 200)) return false;
        const double a = i - 200.0, b = k - 70.0;
        const double q = std::sqrt(a * a + b * b);
        return q >= 30 && q <= 45;
    });
    auto t0 = std::chrono::steady_clock::now();
    const TopologyReport t = AnalyzeTopology(g);
    auto t1 = std::chrono::steady_clock::now();
    const ArchReport a = FindArch(g);
    auto t2 = std::chrono::steady_clock::now();
    const double analyze = std::chrono::duration<double>(t1 - t0).count();
    const double arch = std::chrono::duration<double>(t2 - t1).count();
    std::printf("AnalyzeTopology 400x400x200: %.3f s, FindArch: %.3f s\n", analyze, arch);
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.tunnels, 1);
    EXPECT_TRUE(a.found) << a.summary;
    // Inside the ring's hole (x 170..230), above the ground.
    EXPECT_GE(a.spanX0, 165);
    EXPECT_LE(a.spanX1, 235);
    EXPECT_GE(a.openingMinZ, 40);
    EXPECT_GE(a.spanY0, 180);
    EXPECT_LE(a.spanY1, 220);
}

}  // namespace
}  // namespace strata

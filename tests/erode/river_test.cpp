// water.fill = "river": the corridor the channel and its banks cover, the D8 path a river
// follows on a valley, the inflows' discharge, the planner against the builder, and a short CPU
// run whose water volume balances (in = out + stored) particle for particle.
#include "src/erode/river.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cuda/simulation.h"
#include "src/common/error.h"
#include "src/scene/river_corridor.h"
#include "src/scene/scene_builder.h"
#include "src/scene/scene_plan.h"
#include "src/scene/terrain_profile.h"

namespace strata {
namespace {

// A valley of 1 m cells draining east: the floor (row `kFloorRow`) falls 0.05 m a cell from
// 3 m at the west edge, the sides rise 0.5 m a row, so D8 runs down the floor to the east edge;
// a headwall rising 1.5 m a cell over the first 3 columns closes it upstream, as the ground
// above a channel head does (on a flat floor the source's water would spread back west).
constexpr int kCols = 30, kRows = 17, kFloorRow = 8;

Heightfield Valley() {
    Heightfield h;
    h.width = kCols;
    h.height = kRows;
    h.sourcePath = "valley.tif";
    for (int row = 0; row < kRows; ++row)
        for (int col = 0; col < kCols; ++col)
            h.z.push_back(float(3.0 - 0.05 * col + 0.5 * std::abs(row - kFloorRow) +
                                1.5 * std::max(0, 3 - col)));
    h.valid.assign(h.z.size(), 1);
    return h;
}

SceneConfig ValleyRiver() {
    SceneConfig c;
    c.water.fill = "river";
    c.water.splashHeight = 0.5;
    c.water.river.source = "main";
    c.water.river.minArea = 20e-6;  // 20 m^2: the floor from its 3rd cell on
    c.water.river.discharge = 6.0;
    c.water.river.width = 4.0;
    c.water.river.depth = 1.2;
    c.water.river.bankWidth = 2.0;
    c.sim.spacing = 0.4;
    c.sim.erosionDepth = 0.8;
    c.sim.duration = 1.0;
    c.sim.maxSpeed = 3.0;
    LayerSpec rock;
    rock.name = "rock";
    rock.activationEnergy = 4.0;
    rock.thickness = 3.0;
    LayerSpec bedrock;
    bedrock.name = "bedrock";
    bedrock.activationEnergy = 50.0;
    bedrock.erodible = false;
    c.layers = {rock, bedrock};
    return c;
}

TEST(RiverCorridor, ChannelWithinHalfTheWidthBanksBeyondWaterOnTheBed) {
    RiverSettings r;
    r.bankWidth = 2.0;
    RiverPath p;
    p.points = {{2.0, 5.0, 10.0}, {20.0, 5.0, 8.2}};
    p.width = 4.0;
    p.depth = 1.5;
    r.paths = {p};
    const ColumnGrid g{26, 12, 0.5, 0.5, 1.0, 1.0};  // 1 m columns, centres at i + 1/2
    const RiverCorridor c = RiverCorridorColumns(r, g);
    auto channel = [&](int i, int j) { return c.channel[g.Index(i, j)] != 0; };
    auto corridor = [&](int i, int j) { return c.corridor[g.Index(i, j)] != 0; };
    for (int j = 0; j < 12; ++j) {  // across x = 10.5: |y - 5| <= 2 channel, <= 4 corridor
        const double dy = std::fabs(j + 0.5 - 5.0);
        EXPECT_EQ(channel(10, j), dy <= 2.0) << j;
        EXPECT_EQ(corridor(10, j), dy <= 4.0) << j;
    }
    EXPECT_FALSE(corridor(24, 5));  // 4.5 m beyond the path's end: outside
    EXPECT_TRUE(corridor(21, 5));   // 1.5 m beyond: a bank round the end
    EXPECT_TRUE(channel(20, 5));    // 0.5 m beyond the end: the channel's round end
    EXPECT_FALSE(channel(1, 5));    // 0.5 m behind the start: no water upstream of a source
    EXPECT_TRUE(corridor(1, 5));
    // The water's surface: the bed, linear along the segment, + the depth.
    EXPECT_NEAR(c.waterTop[g.Index(10, 5)], 10.0 - 1.8 * (10.5 - 2.0) / 18.0 + 1.5, 1e-5);
    EXPECT_DOUBLE_EQ(c.highestWater, 11.5);
    EXPECT_THROW(RiverCorridorColumns(RiverSettings{}, g), UsageError);
}

// The banks: how far each corridor column lies outside the channel (beside it, or behind its
// square start) and the water beside it; the levee stands in the band along the channel's edge
// where the bank is lower than that water + the freeboard; the channel's water starts running
// downstream at Q / (w d).
TEST(RiverCorridor, BanksGiveTheLeveeItsBandAndTopAndTheWaterItsFlow) {
    RiverSettings r;
    r.bankWidth = 2.0;
    RiverPath p;
    p.points = {{2.0, 5.0, 10.0}, {20.0, 5.0, 8.2}};
    p.width = 4.0;
    p.depth = 1.5;
    p.discharge = 12.0;
    r.paths = {p};
    const ColumnGrid g{26, 12, 0.5, 0.5, 1.0, 1.0};
    const RiverCorridor c = RiverCorridorColumns(r, g);
    const RiverBanks& b = c.banks;
    const double water = 10.0 - 1.8 * (10.5 - 2.0) / 18.0 + 1.5;  // at x = 10.5
    for (int j = 0; j < 12; ++j) {
        const size_t e = g.Index(10, j);
        const double dy = std::fabs(j + 0.5 - 5.0);
        if (dy > 4.0) {
            EXPECT_FALSE(b.outside[e] < 1e30f) << j;  // outside the corridor
            EXPECT_EQ(b.LeveeTop(e, 0.0, 1.0), -1e30) << j;
            continue;
        }
        EXPECT_NEAR(b.outside[e], dy - 2.0, 1e-5) << j;
        EXPECT_NEAR(b.water[e], water, 1e-5) << j;
        EXPECT_EQ(b.LeveeShare(e, 1.0, 0.0), dy > 2.0 && dy <= 3.0 ? 1.0 : 0.0) << j;
        // The channel's water: RiverMeanSpeed = 12 / (4 x 1.5) = 2 m/s along +x.
        EXPECT_FLOAT_EQ(c.flow[e][0], dy <= 2.0 ? 2.0f : 0.0f) << j;
        EXPECT_FLOAT_EQ(c.flow[e][1], 0.0f) << j;
    }
    // 0.5 m behind the start, on the path's line: 0.5 m outside the channel's square end.
    EXPECT_NEAR(b.outside[g.Index(1, 5)], 0.5, 1e-5);
    // A planner's entry 1 m across centred 0.5 m outside: half of it lies in a 0.5 m band.
    EXPECT_NEAR(b.LeveeShare(g.Index(10, 7), 0.5, 1.0), 0.5, 1e-9);
    // The levee rises 1 m (the freeboard) above the water where the bank lies below that.
    const size_t bank = g.Index(10, 7);
    EXPECT_NEAR(b.LeveeTop(bank, water - 0.3, 1.0), water + 1.0, 1e-5);
    EXPECT_NEAR(b.LeveeTop(bank, water + 0.9, 1.0), water + 1.0, 1e-5);
    EXPECT_EQ(b.LeveeTop(bank, water + 1.1, 1.0), -1e30);  // a bank high enough: no levee
}

TEST(RiverCorridor, InflowsEmitTheDischargeLayerByLayer) {
    RiverSettings r;
    RiverPath p;
    p.points = {{0.0, 0.0, 1.0}, {3.0, 4.0, 0.5}, {10.0, 4.0, 0.0}};
    p.width = 4.1;
    p.depth = 1.25;
    p.discharge = 6.0;
    p.hasInflow = true;
    r.paths = {p};
    const std::vector<RiverInflow> in = RiverInflows(r, 0.4, 1.0);
    ASSERT_EQ(in.size(), 1u);
    const RiverInflow& f = in[0];
    EXPECT_EQ(f.across, 10);                                     // floor(4.1 / 0.4)
    EXPECT_EQ(f.up, 3);                                          // floor(1.25 / 0.4)
    EXPECT_NEAR(f.across * f.up * 0.064 / f.period, 6.0, 1e-9);  // the discharge
    EXPECT_NEAR(f.speed * f.period, 0.4, 1e-12);                 // one spacing per layer
    EXPECT_EQ(f.layers, size_t(std::floor(1.0 / f.period)));
    EXPECT_EQ(RiverReserveParticles(in), f.layers * 30);
    EXPECT_NEAR(f.dir.x, 0.6f, 1e-6);  // towards (3, 4): the first point a width away
    EXPECT_NEAR(f.dir.y, 0.8f, 1e-6);
}

TEST(River, FollowsTheValleyFloorDownToTheEdge) {
    SceneConfig c = ValleyRiver();
    const std::string said = ResolveRiver(c, Valley());
    EXPECT_NE(said.find("1 source"), std::string::npos) << said;
    ASSERT_EQ(c.water.river.paths.size(), 1u);
    const RiverPath& p = c.water.river.paths[0];
    EXPECT_TRUE(p.hasInflow);
    EXPECT_DOUBLE_EQ(p.discharge, 6.0);
    ASSERT_GE(p.points.size(), 20u);
    // The head lies at the foot of the headwall, then the path runs down the floor.
    EXPECT_LE(p.points[0][0], 4.0);
    for (size_t k = 1; k < p.points.size(); ++k) {
        EXPECT_LT(p.points[k][2], p.points[k - 1][2]) << k;  // downhill
        if (k >= 2) {
            EXPECT_DOUBLE_EQ(p.points[k][1], kRows - 1 - kFloorRow) << k;  // along the floor
        }
    }
    EXPECT_DOUBLE_EQ(p.points.back()[0], kCols - 1);  // leaves at the east edge
}

TEST(River, MaskSourcesAreTracedToTheirOutlet) {
    SceneConfig c = ValleyRiver();
    c.water.river.source = "mask";
    c.water.river.mask = "springs.tif";
    EXPECT_THROW(ResolveRiver(c, Valley()), UsageError);             // no cell > 0 read
    c.water.river.maskSources = {uint32_t(kFloorRow * kCols + 10)};  // (col 10, floor row)
    const std::string said = ResolveRiver(c, Valley());
    EXPECT_NE(said.find("1 source"), std::string::npos) << said;
    ASSERT_EQ(c.water.river.paths.size(), 1u);
    const RiverPath& p = c.water.river.paths[0];
    EXPECT_TRUE(p.hasInflow);
    EXPECT_DOUBLE_EQ(p.points.front()[0], 10.0);
    EXPECT_EQ(p.points.size(), size_t(kCols - 10));  // down the floor to the east edge
    EXPECT_DOUBLE_EQ(p.points.back()[0], kCols - 1);
}

/// Horizontal distance from (x, y) to the polyline of `path`.
double DistanceToPath(const RiverPath& path, double x, double y) {
    double best = 1e30;
    for (size_t s = 0; s + 1 < path.points.size(); ++s) {
        const auto& a = path.points[s];
        const auto& b = path.points[s + 1];
        const double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
        const double t = std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / len2, 0.0, 1.0);
        best = std::min(best, std::hypot(x - a[0] - t * ex, y - a[1] - t * ey));
    }
    return best;
}

TEST(River, ErosionAlongThePathIsCountedByColumn) {
    RiverSettings r;
    RiverPath p;
    p.points = {{0.0, 5.0, 1.0}, {10.0, 5.0, 0.0}};
    r.paths = {p};
    ErodedSurface e;
    e.nx = 10;
    e.ny = 10;
    e.spacing = 1.0;
    e.dissolvedThickness.assign(100, 0.0f);
    e.dissolvedThickness[5 * 10 + 3] = 0.5f;  // centre (3.5, 5.5): 0.5 m off the path
    e.dissolvedThickness[7 * 10 + 3] = 0.5f;  // (3.5, 7.5): 2.5 m off
    e.dissolvedThickness[9 * 10 + 3] = 0.5f;  // (3.5, 9.5): 4.5 m off
    RiverReport report;
    MeasureErosionAlongPath(report, e, r, 3.0);
    EXPECT_EQ(report.erodedColumns, 3u);
    EXPECT_EQ(report.erodedNearPath, 2u);
    // By input cell (a third of the radius, 1 m): 0.5 m, 2.5 m and 4.5 m off the path.
    EXPECT_EQ(report.erodedByCells, (std::array<size_t, 4>{1, 0, 1, 1}));
    EXPECT_NE(report.Text().find("within 1, 2, 3 cells and beyond: 1, 0, 1, 1"), std::string::npos)
        << report.Text();
}

TEST(River, RefusesBadSettingsNamingTheKey) {
    auto message = [](SceneConfig c) {
        try {
            ResolveRiver(c, Valley());
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    SceneConfig c = ValleyRiver();
    c.water.river.discharge = 0.0;
    EXPECT_NE(message(c).find("water.river_discharge"), std::string::npos);
    c = ValleyRiver();
    c.water.river.source = "spring";
    EXPECT_NE(message(c).find("water.river_source"), std::string::npos);
    c = ValleyRiver();
    c.water.river.minArea = 1.0;  // 1 km^2 on a 510 m^2 raster
    EXPECT_NE(message(c).find("water.river_min_area"), std::string::npos);
}

TEST(River, PlanEstimatesTheBuiltCountsRegressionGuard) {
    SceneConfig c = ValleyRiver();
    const Heightfield terrain = Valley();
    ResolveRiver(c, terrain);
    const SceneEstimate exact = EstimateScene(c, terrain);
    const ScenePlan plan = ScenePlanner(c, ProfileTerrain(terrain, 0.0)).Plan(c.sim.spacing);
    const SceneEstimate& e = plan.counts;
    std::printf("river plan: fluid %zu/%zu rock %zu/%zu reserve %zu/%zu walls %zu/%zu\n", e.fluid,
                exact.fluid, e.solute + e.shell, exact.solute + exact.shell, e.reserve,
                exact.reserve, e.boundary, exact.boundary);
    EXPECT_EQ(e.reserve, exact.reserve);  // the same inflows, counted exactly
    // No box walls (the river leaves through open faces), only the levees along the valley's
    // low banks (LeveesWallTheChannelWhereItsBanksAreLow).
    EXPECT_GT(exact.boundary, 0u);
    // A guard, not the 15 % the planner meets on the built-in presets: the corridor is laid on
    // the input's 1 m cells here but on the 0.4 m lattice in the builder, and the water in the
    // valley's V is a few particles thick (measured: fluid -28 %, rock +25 %, levee walls -38 %
    // (an entry's terrain at its centre, not across the 0.8 m band), total +19 %).
    auto relative = [](double a, double b) { return std::fabs(a - b) / b; };
    EXPECT_LT(relative(double(e.boundary), double(exact.boundary)), 0.45);
    EXPECT_LT(relative(double(e.fluid), double(exact.fluid)), 0.35);
    EXPECT_LT(relative(double(e.solute + e.shell), double(exact.solute + exact.shell)), 0.35);
    EXPECT_LT(relative(double(e.Total()), double(exact.Total())), 0.35);
}

TEST(River, OnlyTheCorridorIsSampled) {
    SceneConfig c = ValleyRiver();
    const Heightfield terrain = Valley();
    ResolveRiver(c, terrain);
    const BuiltScene s = BuildScene(c, terrain, Backend::Cpu);
    // The corridor: 2 + 2 m of the path, plus the rock's reach (erosion depth + 2 voxels,
    // diagonally across a lattice column).
    const RiverPath& path = c.water.river.paths.at(0);
    const double reach = 4.0 + (0.8 + 2 * 0.4) * std::sqrt(2.0) + 1e-3;
    for (size_t i = 0; i < s.particles.size(); ++i) {
        const int kind = KindOf(s.particles.pos[i]);
        const double dy = DistanceToPath(path, s.particles.pos[i].x, s.particles.pos[i].y);
        if (kind == int(ParticleKind::Fluid)) {
            EXPECT_LE(dy, 2.0 + 1e-4) << i;
        }
        if (kind == int(ParticleKind::Solute)) {
            EXPECT_LE(dy, reach) << i;
        }
    }
    EXPECT_GT(s.counts.fluid, 0u);
    EXPECT_EQ(s.particles.Count(ParticleKind::Reserve), s.counts.reserve);
}

// The valley's sides rise 0.5 m a row, so its banks 2 m off the floor stand 1 m over it,
// below the 1.2 m deep water: levees wall the channel there, two fluid spacings (0.8 m) thick
// along its edge, up to the splash height (0.5 m) over the water beside them.
TEST(River, LeveesWallTheChannelWhereItsBanksAreLow) {
    SceneConfig c = ValleyRiver();
    const Heightfield terrain = Valley();
    ResolveRiver(c, terrain);
    const BuiltScene s = BuildScene(c, terrain, Backend::Cpu);
    const RiverPath& path = c.water.river.paths.at(0);
    const double floorY = kRows - 1 - kFloorRow, d = c.sim.spacing;
    size_t north = 0, south = 0;
    for (size_t i = 0; i < s.particles.size(); ++i) {
        if (KindOf(s.particles.pos[i]) != int(ParticleKind::Boundary)) continue;
        const Vec4 x = s.particles.pos[i];
        const double off = DistanceToPath(path, x.x, x.y);
        // Outside the channel: beside it, or behind its square start (closing it upstream).
        const auto& a = path.points[0];
        const auto& b = path.points[1];
        const bool behind = (x.x - a[0]) * (b[0] - a[0]) + (x.y - a[1]) * (b[1] - a[1]) < 0;
        EXPECT_TRUE(off > 2.0 - 1e-4 || behind) << i << " " << off;
        EXPECT_LE(off, 2.0 + 2 * d + 0.5 * d * std::sqrt(2.0) + 1e-4) << i;  // within the band
        // Below the top: the highest water (the head's bed + 1.2 m) + the splash height.
        EXPECT_LT(x.z, path.points.front()[2] + 1.2 + 0.5) << i;
        (x.y > floorY ? north : south) += 1;
    }
    EXPECT_GT(north, 0u);
    EXPECT_EQ(north, south);  // the valley is symmetric about its floor
    EXPECT_EQ(s.counts.boundary, north + south);
    // The water starts running down the valley at Q / (w d) = 6 / (4 x 1.2) = 1.25 m/s.
    size_t fluid = 0;
    for (size_t i = 0; i < s.particles.size(); ++i) {
        if (KindOf(s.particles.pos[i]) != int(ParticleKind::Fluid)) continue;
        ++fluid;
        EXPECT_NEAR(std::hypot(s.particles.vel[i].x, s.particles.vel[i].y), 1.25, 1e-5) << i;
        EXPECT_GT(s.particles.vel[i].x, 0.8f) << i;  // downstream: east
    }
    EXPECT_GT(fluid, 0u);
}

// A short CPU run: the inflow emits the discharge layer by layer, the open outflow drains water
// at the east face, and every particle is accounted for: in = out + stored exactly, by count.
TEST(River, VolumeBalancesOverAShortRun) {
    SceneConfig c = ValleyRiver();
    const Heightfield terrain = Valley();
    ResolveRiver(c, terrain);
    const BuiltScene s = BuildScene(c, terrain, Backend::Cpu);
    Simulation sim(s.sim, s.particles);
    sim.AdvanceTo(c.sim.duration);
    const HostParticles end = sim.Snapshot();
    const RiverReport b = MeasureRiverBalance(end, s.counts.fluid, s.counts.reserve, c.sim.spacing);
    std::printf("%s\n", b.Text().c_str());
    EXPECT_EQ(b.unaccounted, 0u);
    const RiverInflow f = RiverInflows(c.water.river, c.sim.spacing, c.sim.duration).at(0);
    // Every layer due by the end left, none early: Q t within one layer of the emitted volume.
    const size_t due = size_t(std::floor(sim.time() / f.period + 1e-9));
    EXPECT_EQ(b.emitted, std::min(due, f.layers) * size_t(f.across * f.up));
    const double layer = f.across * f.up * b.particleVolume;
    EXPECT_LE(std::fabs(double(b.emitted) * b.particleVolume - 6.0 * sim.time()), layer);
    EXPECT_GT(b.drained, 0u);
    // The water leaves where the channel leaves the raster: the east face.
    size_t east = 0;
    const float xHigh = s.sim.sph.domain.hi.x - 2.0f * float(c.sim.spacing);
    for (size_t i = 0; i < end.size(); ++i)
        if (KindOf(end.pos[i]) == int(ParticleKind::Drained)) {
            east += end.pos[i].x > xHigh;
        }
    EXPECT_GE(double(east), 0.9 * double(b.drained));
}

}  // namespace
}  // namespace strata

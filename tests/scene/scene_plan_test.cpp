// The scene planner against the scene builder's exact counts, the auto spacing against its
// budget, and refusals that come before any allocation and name what would fit.
#include "src/scene/scene_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "src/common/error.h"
#include "src/params/preset_io.h"
#include "src/scene/scene_builder.h"
#include "src/scene/terrain_generators.h"

namespace strata {
namespace {

/// The planner's estimate holds the exact totals to this (it sizes runs and chooses spacings;
/// the builder checks the exact counts before it allocates particles).
constexpr double kPlanTolerance = 0.15;

double Relative(double estimate, double exact) {
    return exact > 0 ? std::fabs(estimate - exact) / exact : std::fabs(estimate);
}

void ExpectPlanMatches(const SceneConfig& config, const Heightfield& terrain,
                       const std::string& label) {
    const SceneEstimate exact = EstimateScene(config, terrain);
    const TerrainProfile profile = ProfileTerrain(terrain, config.input.heightOffset);
    const ScenePlan plan = ScenePlanner(config, profile).Plan(config.sim.spacing);
    const SceneEstimate& e = plan.counts;
    std::printf("%-14s fluid %zu/%zu rock %zu/%zu (erodible %zu/%zu) walls %zu/%zu total %zu/%zu\n",
                label.c_str(), e.fluid, exact.fluid, e.solute + e.shell, exact.solute + exact.shell,
                e.solute, exact.solute, e.boundary, exact.boundary, e.Total(), exact.Total());
    EXPECT_LT(Relative(double(e.Total()), double(exact.Total())), kPlanTolerance) << label;
    EXPECT_LT(Relative(double(e.fluid), double(exact.fluid)), kPlanTolerance) << label;
    EXPECT_LT(Relative(double(e.solute + e.shell), double(exact.solute + exact.shell)),
              kPlanTolerance)
        << label;
}

TEST(ScenePlan, EstimatesTheBuiltInScenesCounts) {
    for (const std::string& name : BuiltinPresetNames()) {
        const SceneConfig config = LoadPreset(name);
        ExpectPlanMatches(config, GenerateTerrain(config.terrain, config.seed), name);
    }
}

TEST(ScenePlan, EstimatesAtCoarserAndFinerSpacings) {
    SceneConfig config = LoadPreset("coastal-arch");
    const Heightfield terrain = GenerateTerrain(config.terrain, config.seed);
    for (double d : {0.2, 0.5}) {
        config.sim.spacing = d;
        ExpectPlanMatches(config, terrain, "arch d=" + std::to_string(d).substr(0, 3));
    }
}

/// A tilted plane rising out of a sea: a coast of any size, for the planner alone.
Heightfield Coast(int cells, double cellSize, double low, double high) {
    Heightfield hf;
    hf.width = hf.height = cells;
    hf.cellSizeX = hf.cellSizeY = cellSize;
    hf.z.resize(hf.CellCount());
    hf.valid.assign(hf.CellCount(), 1);
    for (int r = 0; r < cells; ++r)
        for (int c = 0; c < cells; ++c)
            hf.z[hf.Index(c, r)] = float(low + (high - low) * c / (cells - 1));
    return hf;
}

TEST(ScenePlan, AutoSpacingFillsTheBudgetAndSaysWhy) {
    SceneConfig config = LoadPreset("coastal-arch");
    config.sim.spacing = 0.0;  // auto
    config.sim.maxParticles = 60000;
    const Heightfield terrain = Coast(200, 0.5, -1.0, 8.0);
    const TerrainProfile profile = ProfileTerrain(terrain, 0.0);
    PlanLimits limits = LimitsFor(config, Backend::Cpu);
    const SpacingChoice choice = ChooseSpacing(config, profile, limits);
    EXPECT_NE(choice.why.find("auto"), std::string::npos) << choice.why;
    EXPECT_LE(choice.plan.counts.Total(), 60000u);
    // The finest that fits: 10 % finer would not.
    const ScenePlan finer = ScenePlanner(config, profile).Plan(choice.spacing * 0.9);
    EXPECT_GT(finer.counts.Total(), 60000u);
    // The builder's exact count at the chosen spacing stays near the budget.
    config.sim.spacing = choice.spacing;
    const SceneEstimate exact = EstimateScene(config, terrain);
    EXPECT_LT(double(exact.Total()), 60000 * (1 + kPlanTolerance));
}

TEST(ScenePlan, AutoSpacingIsNeverFinerThanAThirdOfTheCell) {
    SceneConfig config = LoadPreset("coastal-arch");
    config.sim.spacing = 0.0;
    config.sim.maxParticles = 4000000000u;
    const Heightfield terrain = Coast(40, 1.5, -1.0, 8.0);
    const SpacingChoice choice =
        ChooseSpacing(config, ProfileTerrain(terrain, 0.0), LimitsFor(config, Backend::Cpu));
    EXPECT_DOUBLE_EQ(choice.spacing, 0.5);
    EXPECT_NE(choice.why.find("third of the input cell"), std::string::npos) << choice.why;
}

// Water shallower than a cell still gets 3 particles through its mean depth: the third-of-a-cell
// floor gives way (a 3 m-cell coast under 1-2 m of sea; a third of the cell would be 1 m).
TEST(ScenePlan, AutoSpacingGoesFinerThanACellForShallowWater) {
    SceneConfig config = LoadPreset("coastal-arch");
    config.sim.spacing = 0.0;
    const Heightfield terrain = Coast(12, 3.0, 0.0, 8.0);
    const TerrainProfile profile = ProfileTerrain(terrain, 0.0);
    const double depth = ScenePlanner(config, profile).MeanWaterDepth();
    ASSERT_LT(depth, 3.0);
    const SpacingChoice choice = ChooseSpacing(config, profile, LimitsFor(config, Backend::Cpu));
    EXPECT_DOUBLE_EQ(choice.spacing, depth / 3.0);
    EXPECT_NE(choice.why.find("third of the mean water depth"), std::string::npos) << choice.why;
}

TEST(ScenePlan, AHugeSceneIsRefusedNamingTheSpacingThatFits) {
    SceneConfig config = LoadPreset("coastal-arch");  // 0.3 m particles
    config.sim.maxParticles = 1000000;
    const Heightfield terrain = Coast(4096, 10.0, -20.0, 60.0);  // 41 km of coast
    try {
        ChooseSpacing(config, ProfileTerrain(terrain, 0.0), LimitsFor(config, Backend::Cpu));
        FAIL() << "a 41 km scene at 0.3 m was not refused";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("sim.spacing"), std::string::npos) << m;
        EXPECT_NE(m.find("finest spacing that fits"), std::string::npos) << m;
        EXPECT_NE(m.find("--set sim.spacing="), std::string::npos) << m;
    }
}

TEST(ScenePlan, DryTerrainIsRefusedWithALevelThatFloodsIt) {
    SceneConfig config = LoadPreset("coastal-arch");  // water.level 3.5 m
    const Heightfield terrain = Coast(50, 1.0, 200.0, 400.0);
    try {
        ChooseSpacing(config, ProfileTerrain(terrain, 0.0), LimitsFor(config, Backend::Cpu));
        FAIL() << "dry terrain not refused";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("water.level"), std::string::npos) << m;
        const size_t at = m.find("--set water.level=");
        ASSERT_NE(at, std::string::npos) << m;
        const double level = std::stod(m.substr(at + 18));
        const TerrainProfile profile = ProfileTerrain(terrain, 0.0);
        const double flooded = profile.WetArea(level) / (50.0 * 50.0);
        EXPECT_GT(flooded, 0.05) << m;  // "floods 10 % of the area"
        EXPECT_LT(flooded, 0.15) << m;
    }
}

TEST(ScenePlan, WallsBuriedUnderTheRockAreLeftOut) {
    const SceneConfig config = LoadPreset("coastal-arch");
    const Heightfield terrain = GenerateTerrain(config.terrain, config.seed);
    const BuiltScene scene = BuildScene(config, terrain, Backend::Cpu);
    // No wall particle lies deeper than water can reach below the lowest terrain within a
    // kernel radius (2 spacings) of it: the floor under the whole headland is gone.
    const RockLattice& L = scene.lattice;
    const double d = config.sim.spacing;
    const double reach = WaterReachBelowSurface(
        int(std::ceil(config.sim.erosionDepth / L.spacing - 1e-6)), L.spacing, d);
    size_t walls = 0, floor = 0;
    for (size_t i = 0; i < scene.particles.size(); ++i) {
        const Vec4 x = scene.particles.pos[i];
        if (KindOf(x) != int(ParticleKind::Boundary)) continue;
        ++walls;
        floor += x.z < L.zLow;
        float lowest = 1e30f;
        for (int j = 0; j < L.ny; ++j)
            for (int c = 0; c < L.nx; ++c)
                if (std::fabs(L.X(c) - x.x) <= 2 * d + L.spacing &&
                    std::fabs(L.Y(j) - x.y) <= 2 * d + L.spacing)
                    lowest = std::min(lowest, L.surface[L.Column(c, j)]);
        EXPECT_GE(x.z, lowest - reach - 1e-3) << "wall at " << x.x << ", " << x.y << ", " << x.z;
    }
    EXPECT_LT(floor, walls / 10) << "most of the floor lies under the rock";
    EXPECT_EQ(walls, scene.counts.boundary);
    EXPECT_GT(walls, 0u);
}

/// A sea along x = 0 rising to a plateau at 6 m with a closed pit 4 m deep in it.
Heightfield CoastWithAPit() {
    Heightfield hf = Coast(80, 0.25, 0.0, 6.0);
    for (int r = 0; r < hf.height; ++r)
        for (int c = 0; c < hf.width; ++c) {
            hf.z[hf.Index(c, r)] = float(std::min(6.0, c * 0.25));  // 0 .. 6 m within 6 m
            const double dx = c - 55.0, dy = r - 40.0;
            if (dx * dx + dy * dy < 100.0) hf.z[hf.Index(c, r)] = 2.0f;  // the pit: 2.5 m deep
        }
    return hf;
}

size_t InThePit(const BuiltScene& scene, ParticleKind kind) {
    size_t n = 0;
    for (const Vec4& x : scene.particles.pos)
        if (KindOf(x) == int(kind) && std::hypot(x.x - 55 * 0.25, x.y - 40 * 0.25) < 2.5) ++n;
    return n;
}
size_t FluidInThePit(const BuiltScene& scene) { return InThePit(scene, ParticleKind::Fluid); }
size_t RockInThePit(const BuiltScene& scene) { return InThePit(scene, ParticleKind::Solute); }

TEST(ScenePlan, ClosedPitsStayDryUnlessWaterFillsAll) {
    SceneConfig config = LoadPreset("coastal-arch");  // water.level 3.5 m, fill = sea
    const Heightfield terrain = CoastWithAPit();
    const BuiltScene sea = BuildScene(config, terrain, Backend::Cpu);
    EXPECT_EQ(FluidInThePit(sea), 0u);
    EXPECT_GT(sea.counts.fluid, 1000u);
    ExpectPlanMatches(config, terrain, "pit, sea");
    config.water.fill = "all";
    const BuiltScene all = BuildScene(config, terrain, Backend::Cpu);
    EXPECT_GT(FluidInThePit(all), 100u);
    ExpectPlanMatches(config, terrain, "pit, all");
    config.water.fill = "lake";
    EXPECT_THROW(BuildScene(config, terrain, Backend::Cpu), UsageError);
}

// A dry pit behind a plateau above the slab's top (water.level + splash_height) is out of the
// water's reach: no rock is sampled there, unless water fills it or the splash reaches over.
TEST(ScenePlan, NoRockWhereNoWaterCanReach) {
    SceneConfig config = LoadPreset("coastal-arch");  // ceiling 3.5 + 1.5 m, under the 6 m plateau
    const Heightfield terrain = CoastWithAPit();
    const BuiltScene sea = BuildScene(config, terrain, Backend::Cpu);
    EXPECT_EQ(RockInThePit(sea), 0u);
    EXPECT_GT(sea.counts.solute, 1000u);  // the coast's rock is kept
    config.water.fill = "all";
    EXPECT_GT(RockInThePit(BuildScene(config, terrain, Backend::Cpu)), 100u);
    config.water.fill = "sea";
    config.water.splashHeight = 3.0;  // ceiling 6.5 m: the surf spills over the plateau
    const BuiltScene over = BuildScene(config, terrain, Backend::Cpu);
    EXPECT_GT(RockInThePit(over), 100u);
    ExpectPlanMatches(config, terrain, "pit, splash");
}

TEST(ScenePlan, WaterOnlyInClosedBasinsIsRefusedSayingSo) {
    SceneConfig config = LoadPreset("coastal-arch");
    Heightfield terrain = CoastWithAPit();
    for (int r = 0; r < terrain.height; ++r)  // the coast rises out of the sea; the pit stays
        for (int c = 0; c < terrain.width; ++c)
            if (std::hypot(c - 55.0, r - 40.0) >= 10.0) terrain.z[terrain.Index(c, r)] += 4.0f;
    try {
        ChooseSpacing(config, ProfileTerrain(terrain, 0.0), LimitsFor(config, Backend::Cpu));
        FAIL() << "a dry coast with a wet pit was not refused";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("water.fill=all"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace strata

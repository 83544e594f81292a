// Strata layers and scene sampling: layer lookup, ordering errors, rock sampled only within
// reach of the water, a non-erodible shell below, water filled to its level.
#include <gtest/gtest.h>

#include <cfloat>

#include "cuda/engine.h"
#include "src/common/error.h"
#include "src/scene/scene_builder.h"
#include "src/scene/terrain_generators.h"

namespace strata {
namespace {

std::vector<LayerSpec> ThreeLayers() {
    LayerSpec top, mid, bed;
    top.name = "top";
    mid.name = "mid";
    bed.name = "bed";
    top.activationEnergy = 1.0;
    mid.activationEnergy = 0.1;
    mid.topKind = LayerTopKind::Elevation;
    mid.topElevation = 3.0;
    bed.erodible = false;
    bed.topKind = LayerTopKind::Elevation;
    bed.topElevation = 1.0;
    return {top, mid, bed};
}

TEST(Strata, LayerLookupFollowsElevationsAndThicknesses) {
    const StrataModel m(ThreeLayers(), 1);
    EXPECT_EQ(m.LayerAt(0, 0, 4.0, 5.0), 0);
    EXPECT_EQ(m.LayerAt(0, 0, 2.0, 5.0), 1);
    EXPECT_EQ(m.LayerAt(0, 0, 0.5, 5.0), 2);
    std::vector<LayerSpec> byThickness = ThreeLayers();
    byThickness[0].thickness = 2.0;
    byThickness[1].topKind = LayerTopKind::FromAbove;  // top = surface - 2
    const StrataModel t(byThickness, 1);
    EXPECT_EQ(t.LayerAt(0, 0, 3.5, 5.0), 0);
    EXPECT_EQ(t.LayerAt(0, 0, 2.5, 5.0), 1);
}

TEST(Strata, DipTiltsTheLayerTop) {
    std::vector<LayerSpec> l = ThreeLayers();
    l[1].dipDegrees = 45.0;
    l[1].dipDirectionDegrees = 90.0;  // descends towards +x
    const StrataModel m(l, 1);
    EXPECT_NEAR(m.TopOf(1, 0.0, 0.0, 10.0), 3.0, 1e-9);
    EXPECT_NEAR(m.TopOf(1, 1.0, 0.0, 10.0), 2.0, 1e-9);
}

TEST(Strata, OverlappingLayersAreRefusedNamingThePresetKey) {
    std::vector<LayerSpec> l = ThreeLayers();
    l[2].topElevation = 4.0;  // bedrock top above the middle layer's top
    l[2].presetKey = "layers[2]";
    const StrataModel m(l, 1);
    try {
        m.CheckOrdering([](double, double) { return 5.0; }, 10, 10, 1);
        FAIL() << "overlap not detected";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("layers[2].top"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
    }
}

TEST(Strata, BedrockMustCloseTheBottom) {
    std::vector<LayerSpec> l = ThreeLayers();
    l[2].erodible = true;
    EXPECT_THROW(StrataModel(l, 1), Error);
}

SceneConfig Headland() {
    SceneConfig c;
    c.terrain.kind = "headland";
    c.terrain.sizeX = 12;
    c.terrain.sizeY = 10;
    c.terrain.cellSize = 0.25;
    c.terrain.height = 6;
    c.terrain.width = 3;
    c.terrain.neck = 2;
    c.water.level = 3.0;
    c.water.splashHeight = 1.0;
    c.sim.spacing = 0.4;
    c.sim.erosionDepth = 1.2;
    c.layers = ThreeLayers();
    return c;
}

TEST(Scene, RockIsSampledOnlyWithinReachOfTheWater) {
    const SceneConfig c = Headland();
    const Heightfield hf = GenerateTerrain(c.terrain, 1);
    const BuiltScene s = BuildScene(c, hf, Backend::Cpu);
    const double ceiling = c.water.level + c.water.splashHeight;
    size_t rock = 0;
    for (size_t i = 0; i < s.particles.size(); ++i) {
        const Vec4 x = s.particles.pos[i];
        if (KindOf(x) != int(ParticleKind::Solute)) continue;
        ++rock;
        EXPECT_LT(x.z, ceiling + 1e-3) << "rock above the splash height";
        // No deeper than erosion depth + the two-voxel shell below the lowest open surface.
        EXPECT_GT(x.z, s.lattice.zLow) << "rock below the lattice";
    }
    EXPECT_EQ(rock, s.counts.solute + s.counts.shell);
    EXPECT_GT(s.counts.fluid, 0u);
    // Far fewer rock particles than the full volume under the terrain would need.
    double fullVolume = 0;
    for (float h : s.lattice.surface) fullVolume += (h - s.lattice.zLow);
    const double cell = s.lattice.spacing * s.lattice.spacing;
    EXPECT_LT(double(rock), 0.8 * fullVolume * cell / std::pow(s.lattice.spacing, 3));
}

// Water and rock fill the space between them without a gap or an overlap, whatever the solute
// spacing: the nearest water particle sits (df + ds) / 2 from the rock's particles.
TEST(Scene, WaterMeetsRockAtHalfTheSumOfTheSpacings) {
    for (double ds : {0.4, 0.2, 0.6}) {  // coarser than 1.67 d is refused (below)
        SceneConfig c = Headland();
        c.sim.soluteSpacing = ds;
        const BuiltScene s = BuildScene(c, GenerateTerrain(c.terrain, 1), Backend::Cpu);
        std::vector<Vec3> rock, water;
        for (size_t i = 0; i < s.particles.size(); ++i) {
            const Vec4 x = s.particles.pos[i];
            if (KindOf(x) == int(ParticleKind::Solute)) rock.push_back(Xyz(x));
            if (KindOf(x) == int(ParticleKind::Fluid)) water.push_back(Xyz(x));
        }
        ASSERT_FALSE(water.empty());
        double nearest = 1e30;
        for (const Vec3& w : water)
            for (const Vec3& r : rock) nearest = std::min(nearest, double(Norm2(w - r)));
        const double expected = 0.5 * (c.sim.spacing + ds);
        // The hydrostatic start then moves water down by the squeeze of the whole column,
        // H (1 - (1 + rho0 g H / B)^(-1/gamma)) (CompressToHydrostaticRest; squeezed harder
        // where rock holds part of a kernel, and still within this bound of the rock).
        const SphParams& sph = s.sim.sph;
        const double depth = c.water.level - s.lattice.zLow;
        const double squeeze =
            depth * (1.0 - std::pow(1.0 + sph.restDensity * 9.81 * depth / sph.Stiffness(),
                                    -1.0 / sph.gamma));
        EXPECT_GE(std::sqrt(nearest), expected * (1 - 1e-3) - squeeze) << "ds " << ds;
        // The lattices are not aligned: somewhere along the shore water comes within a
        // quarter spacing of the bound (measured: 0.332 for 0.3, 0.663 for 0.6).
        EXPECT_LT(std::sqrt(nearest), expected + 0.25 * c.sim.spacing) << "ds " << ds;
    }
}

// Rock's face neighbours (the rock components' bonds) must lie within the water's neighbour
// cells: a rock spacing above 1.67 x sim.spacing is refused, naming the key.
TEST(Scene, TooCoarseARockSpacingIsRefused) {
    SceneConfig c = Headland();
    c.sim.soluteSpacing = 0.8;
    try {
        BuildScene(c, GenerateTerrain(c.terrain, 1), Backend::Cpu);
        FAIL() << "rock at 2x the water's spacing was not refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("sim.solute_spacing"), std::string::npos) << e.what();
    }
}

TEST(Scene, ShellIsNonErodibleAndLayersCarryTheirEnergy) {
    const SceneConfig c = Headland();
    const BuiltScene s = BuildScene(c, GenerateTerrain(c.terrain, 1), Backend::Cpu);
    size_t shell = 0, mid = 0;
    for (size_t i = 0; i < s.particles.size(); ++i) {
        if (KindOf(s.particles.pos[i]) != int(ParticleKind::Solute)) continue;
        if (s.particles.activation[i] == FLT_MAX) {
            ++shell;
        } else if (s.particles.layer[i] == 1) {
            ++mid;
            EXPECT_FLOAT_EQ(s.particles.activation[i], 0.1f);
        }
        if (s.particles.layer[i] == 2) {
            EXPECT_EQ(s.particles.activation[i], FLT_MAX);
        }
    }
    EXPECT_EQ(shell, s.counts.shell);
    EXPECT_GT(mid, 0u);
}

TEST(Scene, WaterFillsToItsLevelOnly) {
    const SceneConfig c = Headland();
    const BuiltScene s = BuildScene(c, GenerateTerrain(c.terrain, 1), Backend::Cpu);
    for (size_t i = 0; i < s.particles.size(); ++i)
        if (KindOf(s.particles.pos[i]) == int(ParticleKind::Fluid)) {
            EXPECT_LT(s.particles.pos[i].z, c.water.level);
        }
}

// The fluid lattice covers the rock lattice to its last column even where the spacing makes
// nx d / d round below nx (117 d / d = 116.99999999999999 at this spacing, the auto spacing a
// Jacksboro window gave): floor() dropped the whole last strip of water.
TEST(Scene, WaterReachesTheLastColumnWhateverTheRounding) {
    const double d = 19.686747782769814;
    ASSERT_LT(117.0 * d / d, 117.0);  // the rounding this test is about
    Heightfield hf;
    hf.width = 118;
    hf.height = 8;
    hf.cellSizeX = hf.cellSizeY = 1.0001 * d;
    hf.z.assign(hf.CellCount(), 0.0f);
    hf.valid.assign(hf.CellCount(), 1);
    SceneConfig c;
    c.sim.spacing = d;
    c.water.level = 3.2 * d;
    c.water.splashHeight = d;
    c.layers = ThreeLayers();
    const BuiltScene s = BuildScene(c, hf, Backend::Cpu);
    ASSERT_EQ(s.lattice.nx, 117);
    float farthest = 0.0f;
    for (size_t i = 0; i < s.particles.size(); ++i)
        if (KindOf(s.particles.pos[i]) == int(ParticleKind::Fluid))
            farthest = std::max(farthest, s.particles.pos[i].x);
    EXPECT_GT(farthest, (s.lattice.nx - 1) * d) << "no water over the last rock column";
}

TEST(Scene, ImpossibleSceneIsRefusedBeforeAllocating) {
    const SceneConfig c = Headland();
    try {
        BuildScene(c, GenerateTerrain(c.terrain, 1), Backend::Cpu, 1 << 20);
        FAIL() << "not refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
    }
}

/// A run whose loose rock may move as rigid bodies has their arrays in its memory figure (they
/// are made mid-run, at the first body: running out of device memory there would lose the run):
/// 65 bytes more per particle, the plan's estimate and the built scene's alike; none with
/// sim.rigid_bodies = false (whose scene differs too: a body needs its rock whole).
TEST(Scene, TheMemoryFigureHoldsTheBodiesArraysWhereBodiesMayMove) {
    SceneConfig c = Headland();
    const Heightfield terrain = GenerateTerrain(c.terrain, 1);
    c.sim.rigidBodies = true;
    const BuiltScene with = BuildScene(c, terrain, Backend::Cpu);
    const SceneEstimate estimated = EstimateScene(c, terrain);
    c.sim.rigidBodies = false;
    const BuiltScene without = BuildScene(c, terrain, Backend::Cpu);
    EXPECT_TRUE(with.sim.rigidBodies);
    EXPECT_FALSE(without.sim.rigidBodies);
    EXPECT_EQ(EngineBytes(1000, 10, PressureSolver::Wcsph, false, true) -
                  EngineBytes(1000, 10, PressureSolver::Wcsph, false, false),
              65000u);
    const double perWith = double(with.counts.bytes) / double(with.counts.Total());
    const double perWithout = double(without.counts.bytes) / double(without.counts.Total());
    EXPECT_GT(perWith - perWithout, 60.0) << perWith << " against " << perWithout;
    EXPECT_EQ(estimated.bytes, with.counts.bytes);
}

TEST(Scene, UnknownGeneratorNamesTheKey) {
    TerrainGenerator g;
    g.kind = "volcano";
    try {
        GenerateTerrain(g, 1);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("terrain.generator"), std::string::npos);
    }
}

}  // namespace
}  // namespace strata

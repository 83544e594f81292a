// Golden-image regression tests: fixed inputs, fixed cameras, compared with golden/*.png.
#include "tests/render/golden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/heightfield_mesh.h"
#include "render/vdb_mesh.h"
#include "render/views.h"
#include "tests/render/test_scenes.h"

namespace strata::render {
namespace {

using testing::MatchesGolden;

RenderOptions SmallOptions() {
    RenderOptions options;
    options.width = 256;
    options.height = 192;
    return options;
}

TEST(RenderGolden, MesaStrataOrbit) {
    RenderOptions options = SmallOptions();
    options.camera = {215.0, 28.0, 0.0, 35.0};
    options.lighting.sunAzimuthDeg = 240.0;
    options.lighting.sunElevationDeg = 35.0;
    options.verticalExaggeration = 1.5;
    const Image image =
        RenderHeightfield(testing::MesaTerrain(), options, testing::StrataColors(12.0));
    EXPECT_TRUE(MatchesGolden("mesa_strata_orbit", image));
}

TEST(RenderGolden, KagweneOrbitWithWater) {
    RenderOptions options = SmallOptions();
    options.camera = {290.0, 40.0, 0.0, 35.0};  // from the low western side
    options.water = Water{1380.0};
    const Image image = RenderHeightfield(testing::KagweneTerrain(), options);
    EXPECT_TRUE(MatchesGolden("kagwene_orbit_water", image));
}

TEST(RenderGolden, KagweneHillshade) {
    RenderOptions options = SmallOptions();
    options.lighting.sunAzimuthDeg = 45.0;  // across the westward regional slope: more relief
    options.lighting.sunElevationDeg = 40.0;
    const Image image = RenderHillshade(testing::KagweneTerrain(), options);
    EXPECT_TRUE(MatchesGolden("kagwene_hillshade", image));
}

TEST(RenderGolden, ArchOrbit) {
    const Mesh ground = MeshFromHeightfield(testing::ArchGround());
    const Mesh arch = MeshFromLevelSet(testing::ArchLevelSet());
    RenderOptions options = SmallOptions();
    options.camera = {200.0, 15.0, 0.0, 35.0};
    options.lighting.sunAzimuthDeg = 235.0;
    options.lighting.sunElevationDeg = 40.0;
    const auto groundColor = [](double, double, double) { return Color3{0.55f, 0.6f, 0.45f}; };
    const Image image =
        RenderMeshes({{&ground, groundColor}, {&arch, testing::StrataColors(4.0)}}, options);
    EXPECT_TRUE(MatchesGolden("arch_orbit", image));
}

TEST(RenderGolden, DepthMapWithScaleBar) {
    const Heightfield terrain = testing::KagweneTerrain();
    // A stand-in erosion depth: 4 m per unit of slope, NaN where a neighbour is nodata.
    std::vector<float> depth(terrain.CellCount(), 0.0f);
    for (int row = 1; row + 1 < terrain.height; ++row) {
        for (int col = 1; col + 1 < terrain.width; ++col) {
            const size_t i = terrain.Index(col, row);
            if (!terrain.IsValid(col - 1, row) || !terrain.IsValid(col + 1, row) ||
                !terrain.IsValid(col, row - 1) || !terrain.IsValid(col, row + 1)) {
                depth[i] = NAN;
                continue;
            }
            const double gx =
                (terrain.At(col + 1, row) - terrain.At(col - 1, row)) / (2.0 * terrain.cellSizeX);
            const double gy =
                (terrain.At(col, row + 1) - terrain.At(col, row - 1)) / (2.0 * terrain.cellSizeY);
            depth[i] = float(4.0 * std::hypot(gx, gy));
        }
    }
    DepthMapOptions options;
    options.width = 256;
    options.height = 192;
    const Image image = RenderDepthMap(terrain, depth, options);
    EXPECT_TRUE(MatchesGolden("depth_map", image));
}

TEST(RenderGolden, BeforeAfterPair) {
    RenderOptions options = SmallOptions();
    options.width = 400;
    options.height = 160;
    options.camera = {215.0, 30.0, 0.0, 35.0};
    options.lighting.sunAzimuthDeg = 240.0;
    options.lighting.sunElevationDeg = 35.0;
    options.verticalExaggeration = 1.5;
    const Image image = RenderBeforeAfter(testing::MesaTerrain(), testing::MesaTerrain(25.0),
                                          options, testing::StrataColors(12.0));
    EXPECT_EQ(image.width, 400);
    EXPECT_TRUE(MatchesGolden("before_after", image));
}

}  // namespace
}  // namespace strata::render

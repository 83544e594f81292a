// Fitted presets are scale-free (issue 15): coastal-arch's own headland and the same headland
// 10x larger (heights and cells), each eroded under the fitted preset at the same relative
// spacing, dissolve the same fraction of every layer. Froude similarity makes the two scenes
// the same up to float rounding: the same particles and steps, every length x10, every time
// x10^1/2; a key left unscaled (a rate, a hardness, a time step cap) shows as a factor.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "src/erode/erode_run.h"
#include "src/terrain/gdal_heightfield.h"

namespace strata {
namespace {

namespace fs = std::filesystem;

/// The target for coastal-arch at 1x and 10x (README: 2.2 % at 0.4 m / 4 m, 16 s).
constexpr double kWeakLayerTolerance = 0.20;

ErodeSummary ErodeAt(const std::string& input, const fs::path& dir, double scale) {
    ErodeOptions o;
    o.input = input;
    o.output = (dir / ("eroded_x" + std::to_string(int(scale)) + ".tif")).string();
    o.preset = "coastal-arch";
    o.device = "cpu";
    // CI size: 0.8 m particles for 4 s on the 20 m headland, faces receding 2x faster than the
    // preset's 0.3 m/s so that a quarter of the shale goes; --set values are used as given, so
    // they are scaled here as the fit scales the preset's (lengths s, times and speeds s^1/2).
    o.overrides = {"sim.spacing=" + std::to_string(0.8 * scale),
                   "sim.duration=" + std::to_string(4.0 * std::sqrt(scale)),
                   "sim.dissolution_rate=" + std::to_string(0.6 * std::sqrt(scale))};
    return RunErode(o, {}, {});
}

TEST(Erode, FittedCoastalArchIsScaleFree) {
    const fs::path dir = fs::temp_directory_path() / "strata_erode_test_scale_free";
    fs::remove_all(dir);
    fs::create_directories(dir);
    ErodeOptions generate;  // the preset's own headland, as a raster
    generate.output = (dir / "own").string();
    generate.preset = "coastal-arch";
    generate.device = "cpu";
    generate.noDissolution = true;
    RunErode(generate, {}, {});
    const std::string small = (dir / "own" / "terrain_before.tif").string();
    Heightfield large = ReadHeightfield(small);
    for (float& z : large.z) z *= 10.0f;
    large.cellSizeX *= 10.0;
    large.cellSizeY *= 10.0;
    ASSERT_TRUE(large.geo.hasGeotransform) << "terrain_before.tif carries the cell size";
    for (double& g : large.geo.geotransform) g *= 10.0;
    large.sourcePath.clear();
    const std::string largePath = (dir / "headland_x10.tif").string();
    WriteHeightfield(large, largePath);

    const ErodeSummary a = ErodeAt(small, dir, 1.0), b = ErodeAt(largePath, dir, 10.0);
    EXPECT_NEAR(b.fit.scale / a.fit.scale, 10.0, 1e-3);
    EXPECT_EQ(a.counts.Total(), b.counts.Total());
    EXPECT_EQ(a.steps.steps, b.steps.steps);
    ASSERT_EQ(a.eroded.layers.size(), b.eroded.layers.size());
    for (size_t l = 0; l < a.eroded.layers.size(); ++l) {
        const LayerTally &x = a.eroded.layers[l], &y = b.eroded.layers[l];
        if (x.sampledVolume == 0) {  // a layer below the simulated band (bedrock)
            EXPECT_EQ(y.sampledVolume, 0.0) << x.name;
            continue;
        }
        EXPECT_NEAR(y.sampledVolume / x.sampledVolume, 1000.0, 1e-6 * 1000.0) << x.name;
        const double fx = x.dissolvedVolume / x.sampledVolume;
        const double fy = y.dissolvedVolume / y.sampledVolume;
        std::printf("%-14s dissolved fraction x1 %.4f  x10 %.4f\n", x.name.c_str(), fx, fy);
        if (x.name == "shale") {  // the weak layer: the target
            EXPECT_GT(fx, 0.05) << "too little dissolves at CI size to compare";
            EXPECT_LT(std::fabs(fy - fx) / fx, kWeakLayerTolerance);
        } else {  // the hard layers barely dissolve: within 1 % of their volume
            EXPECT_NEAR(fy, fx, 0.01) << x.name;
        }
    }
}

}  // namespace
}  // namespace strata

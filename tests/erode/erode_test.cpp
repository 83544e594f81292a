// The erode job end to end: bit-exact round trip without dissolution on a real DEM, the
// coastal-arch preset forming an arch, and the weak layer receding most.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "src/common/error.h"
#include "src/erode/erode_run.h"
#include "src/params/preset_io.h"
#include "src/terrain/gdal_heightfield.h"
#include "src/terrain/raw_heightfield.h"

namespace strata {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("strata_erode_test_" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

TEST(Erode, NoDissolutionRoundTripIsBitExactOnARealDem) {
    const fs::path dir = TempDir("roundtrip");
    const std::string in = std::string(STRATA_TERRAINS_DIR) + "/kagwene_cameroon_30m_utm32n.tif";
    ErodeOptions o;
    o.input = in;
    o.output = (dir / "out.tif").string();
    o.preset = "river-bed";
    o.device = "cpu";
    o.noDissolution = true;
    // Coarse and shallow: the pipeline runs whole, only the dissolution is off.
    o.overrides = {"sim.spacing=60", "water.level=1400", "sim.erosion_depth=60"};
    const ErodeSummary s = RunErode(o, {}, {});
    EXPECT_GT(s.counts.Total(), 0u);
    const Heightfield a = ReadHeightfield(in), b = ReadHeightfield(o.output);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    EXPECT_EQ(0, std::memcmp(a.z.data(), b.z.data(), a.z.size() * sizeof(float)));
    EXPECT_EQ(a.geo.geotransform, b.geo.geotransform);
    EXPECT_EQ(a.geo.crsWkt, b.geo.crsWkt);
    EXPECT_EQ(a.nodata, b.nodata);
    EXPECT_EQ(a.valid, b.valid);
}

/// A headerless .r32 (here the Kagwene DEM's heights) runs with its size and spacing given as
/// [input] keys and comes back bit for bit with dissolution off; without its size it is a usage
/// error naming the key, before anything runs.
TEST(Erode, ARawHeightfieldRunsWithItsSizeAndSpacingGiven) {
    const fs::path dir = TempDir("raw_input");
    const Heightfield dem =
        ReadHeightfield(std::string(STRATA_TERRAINS_DIR) + "/kagwene_cameroon_30m_utm32n.tif");
    const std::string in = (dir / "kagwene.r32").string();
    WriteRawHeightfield(dem, in);
    ErodeOptions o;
    o.input = in;
    o.output = (dir / "out.r32").string();
    o.preset = "river-bed";
    o.device = "cpu";
    o.noDissolution = true;
    o.overrides = {"sim.spacing=60", "water.level=1400", "sim.erosion_depth=60"};
    try {
        RunErode(o, {}, {});
        ADD_FAILURE() << "a raw input without its size ran";
    } catch (const UsageError& e) {
        EXPECT_EQ(e.where(), "input.raw_width") << e.what();
    }
    EXPECT_FALSE(fs::exists(o.output));
    o.overrides.push_back("input.raw_width=" + std::to_string(dem.width));
    o.overrides.push_back("input.raw_height=" + std::to_string(dem.height));
    o.overrides.push_back("input.cell_size=30");
    const ErodeSummary s = RunErode(o, {}, {});
    EXPECT_GT(s.counts.fluid, 0u);
    std::ifstream a(in, std::ios::binary), b(o.output, std::ios::binary);
    const std::string inBytes((std::istreambuf_iterator<char>(a)), {}),
        outBytes((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(inBytes.size(), size_t(dem.width) * dem.height * 4);
    EXPECT_TRUE(inBytes == outBytes);
}

TEST(Erode, RefusesToOverwriteTheInput) {
    const fs::path dir = TempDir("overwrite");
    const fs::path in = dir / "in.tif";
    fs::copy_file(std::string(STRATA_TERRAINS_DIR) + "/kagwene_cameroon_30m_utm32n.tif", in);
    const auto before = fs::file_size(in);
    ErodeOptions o;
    o.input = in.string();
    o.output = in.string();
    o.preset = "river-bed";
    EXPECT_THROW(RunErode(o, {}, {}), Error);
    EXPECT_EQ(fs::file_size(in), before);
}

/// Every built-in preset builds its scene and runs a short stretch of simulation.
TEST(Erode, EveryBuiltinPresetRuns) {
    for (const std::string& name : BuiltinPresetNames()) {
        const fs::path dir = TempDir("preset_" + name);
        ErodeOptions o;
        o.output = (dir / "out").string();
        o.preset = name;
        o.device = "cpu";
        o.overrides = {"sim.duration=0.2"};
        o.renderDir = (dir / "render").string();
        ErodeSummary s;
        ASSERT_NO_THROW(s = RunErode(o, {}, {})) << name;
        EXPECT_GT(s.counts.fluid, 0u) << name;
        EXPECT_GT(s.counts.solute, 0u) << name;
        EXPECT_NEAR(s.steps.time, 0.2, 1e-6) << name;
        // The scene's rock is all held by its fixed rock and walls when it starts; 0.2 s cuts
        // nothing loose.
        EXPECT_EQ(s.detached.pieces, 0) << name << ": " << s.detached.Summary();
        EXPECT_TRUE(fs::exists(dir / "out" / "heightmap.tif")) << name;
    }
}

TEST(DetachedRock, SummaryCountsTheBodiesAndTheirVolume) {
    RockComponents rock;
    rock.bodies = {{7, 8}, {40, 1}};
    const DetachedRock d = DescribeDetachedRock(rock, 0.5, "");
    EXPECT_EQ(d.pieces, 2);
    EXPECT_EQ(d.particles, 9);
    EXPECT_DOUBLE_EQ(d.volume, 9 * 0.125);
    EXPECT_NE(d.Summary().find("2 piece(s), 1.125 m^3"), std::string::npos) << d.Summary();
    EXPECT_EQ(DescribeDetachedRock({}, 0.5, "").Summary(), "none");
}

/// The README's demo, unchanged: the default coastal-arch preset on the CPU.
TEST(Erode, CoastalArchFormsAnArchAndTheWeakLayerRecedesMost) {
    const fs::path dir = TempDir("coastal_arch");
    ErodeOptions o;
    o.output = (dir / "out").string();
    o.preset = "coastal-arch";
    o.device = "cpu";
    const ErodeSummary s = RunErode(o, {}, {});
    std::printf("%s", s.Text().c_str());
    EXPECT_TRUE(s.arch.found) << s.arch.summary;
    EXPECT_GE(s.arch.tunnels, 1);
    // Layers top to bottom: cap, shale (weak), limestone, bedrock.
    ASSERT_EQ(s.eroded.layers.size(), 4u);
    const double cap = s.eroded.layers[0].dissolvedVolume;
    const double weak = s.eroded.layers[1].dissolvedVolume;
    const double footing = s.eroded.layers[2].dissolvedVolume;
    EXPECT_GT(weak, cap);
    EXPECT_GT(weak, footing);
    EXPECT_EQ(s.eroded.layers[3].dissolvedVolume, 0.0);  // bedrock never erodes
    EXPECT_TRUE(fs::exists(dir / "out" / "heightmap.tif"));
    EXPECT_TRUE(fs::exists(dir / "out" / "solid.vdb"));
    EXPECT_TRUE(fs::exists(dir / "out" / "masks" / "erosion_depth.tif"));
    EXPECT_TRUE(fs::exists(dir / "out" / "render" / "solid.png"));
    EXPECT_TRUE(fs::exists(dir / "out" / "run.config.toml"));
}

}  // namespace
}  // namespace strata

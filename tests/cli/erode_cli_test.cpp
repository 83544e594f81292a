// `strata erode` and `strata render` from the command line: bad arguments, unknown keys,
// unreadable inputs, an output equal to the input, and a real run with GDAL options.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/cli/run_strata.h"

namespace strata::test {
namespace {

namespace fs = std::filesystem;

bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

fs::path Scratch(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("strata_cli_erode_" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

const std::string kDem = std::string(STRATA_TERRAINS_DIR) + "/kagwene_cameroon_30m_utm32n.tif";

TEST(CliErode, MissingPathsIsAUsageError) {
    const RunResult r = RunStrata("erode");
    EXPECT_EQ(r.exitCode, 2) << r.output;
}

TEST(CliErode, BadDeviceIsAUsageError) {
    const RunResult r = RunStrata("erode --device gpu " + Scratch("dev").string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "--device")) << r.output;
}

TEST(CliErode, UnknownPresetKeyNamesTheNearestValidOne) {
    const RunResult r =
        RunStrata("erode --preset coastal-arch --set water.levle=3 " + Scratch("key").string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "water.levle")) << r.output;
    EXPECT_TRUE(Contains(r.output, "water.level")) << r.output;
}

TEST(CliErode, QuietIsAcceptedAfterTheSubcommand) {
    const RunResult r = RunStrata("erode -q --preset coastal-arch --set water.levle=3 " +
                                  Scratch("quiet").string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "water.levle")) << "-q was not taken: " << r.output;
}

TEST(CliErode, UnreadableInputFailsNamingTheFile) {
    const fs::path dir = Scratch("unreadable");
    const fs::path bad = dir / "garbage.tif";
    std::ofstream(bad) << "not a raster";
    const RunResult r = RunStrata("erode " + bad.string() + " " + (dir / "out.tif").string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, "garbage.tif")) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out.tif"));
}

TEST(CliErode, OutputEqualToInputIsRefusedAndTheInputKept) {
    const fs::path dir = Scratch("same");
    const fs::path in = dir / "dem.tif";
    fs::copy_file(kDem, in);
    const auto size = fs::file_size(in);
    const RunResult r = RunStrata("erode " + in.string() + " " + in.string());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(fs::file_size(in), size);
}

TEST(CliErode, NoDissolutionWithGdalOptionsWritesTheRequestedFormat) {
    const fs::path dir = Scratch("format");
    const fs::path out = dir / "out.tif";
    const RunResult r =
        RunStrata("-q erode " + kDem + " " + out.string() +
                  " --preset river-bed --no-dissolution --set sim.spacing=60 --set water.level=1400"
                  " -co COMPRESS=LZW --masks " +
                  (dir / "masks").string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_TRUE(fs::exists(dir / "masks" / "erosion_depth.tif"));
    EXPECT_TRUE(fs::exists(dir / "out.tif.config.toml"));
    EXPECT_TRUE(Contains(r.output, "arch:")) << r.output;
}

/// The preset as written (absolute heights): its 3.5 m sea lies 1.2 km below this DEM.
TEST(CliErode, ARealDemWithThePresetAsWrittenIsRefusedAtOnceSayingWhy) {
    const fs::path dir = Scratch("default");
    const RunResult r =
        RunStrata("erode " + kDem + " " + (dir / "out.tif").string() + " --set input.fit=none");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "water.level")) << r.output;
    EXPECT_TRUE(Contains(r.output, "--set water.level=")) << r.output;
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliErode, AMissingOutputFolderFailsBeforeSimulating) {
    const fs::path dir = Scratch("nofolder");
    const RunResult r = RunStrata("erode " + kDem + " " + (dir / "no" / "out.tif").string() +
                                  " --preset river-bed --set water.level=1400");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, "output folder")) << r.output;
    EXPECT_FALSE(Contains(r.output, "plan:")) << "it planned before checking: " << r.output;
}

TEST(CliErode, ABadCreationOptionFailsBeforeSimulating) {
    const fs::path dir = Scratch("badco");
    const RunResult r = RunStrata("erode " + kDem + " " + (dir / "out.tif").string() +
                                  " --preset river-bed --set water.level=1400 -co NO_SUCH=1");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(Contains(r.output, "NO_SUCH")) << r.output;
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliErode, AnInputHeightfieldGetsTheAutoSpacing) {
    const fs::path dir = Scratch("auto");
    const RunResult r = RunStrata(
        "erode " + kDem + " " + (dir / "out.tif").string() +
        " --preset river-bed --no-dissolution --set input.fit=none --set water.level=1400");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(Contains(r.output, "sim.spacing auto = 10.2 m")) << r.output;
    EXPECT_TRUE(fs::exists(dir / "out.tif"));
}

TEST(CliRender, BadSizeIsAUsageError) {
    const RunResult r =
        RunStrata("render " + kDem + " " + Scratch("render").string() + "/x.png --size big");
    EXPECT_EQ(r.exitCode, 2) << r.output;
}

TEST(CliRender, OutOfRangeViewOptionsAreUsageErrorsNamingTheOption) {
    const std::string out = Scratch("render_bad").string() + "/x.png";
    for (const std::string option : {"--fov 170.5", "--elevation -91", "--sun-elevation nan",
                                     "--exaggeration 0", "--distance -1", "--view side"}) {
        const RunResult r = RunStrata("render " + kDem + " " + out + " " + option);
        EXPECT_EQ(r.exitCode, 2) << option << "\n" << r.output;
        EXPECT_TRUE(Contains(r.output, option.substr(0, option.find(' ')) + ": ")) << option << "\n"
                                                                                   << r.output;
        EXPECT_FALSE(fs::exists(out)) << option;
    }
}

TEST(CliRender, RendersARealDem) {
    const fs::path out = Scratch("render_ok") / "dem.png";
    const RunResult r = RunStrata("render " + kDem + " " + out.string() + " --size 160x120");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
}

}  // namespace
}  // namespace strata::test

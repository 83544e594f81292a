// strata command line: help, exit codes, and the presets subcommand.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "tests/cli/run_strata.h"

namespace strata::test {
namespace {

bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(Cli, HelpExitsZero) {
    const RunResult r = RunStrata("--help");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(Contains(r.output, "presets")) << r.output;
}

TEST(Cli, VersionNamesTheCommitOfTheBuild) {
    const RunResult r = RunStrata("--version");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(std::regex_match(r.output, std::regex("strata [0-9.]+ \\(commit [0-9a-z-]+\\)\n")))
        << r.output;
}

TEST(Cli, NoSubcommandIsAUsageError) {
    const RunResult r = RunStrata("");
    EXPECT_EQ(r.exitCode, 2) << r.output;
}

TEST(Cli, UnknownValidationIsAUsageError) {
    const RunResult r = RunStrata("validate no-such");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "no-such")) << r.output;
}

TEST(Cli, SoluteRefinementBelongsToSamplingOnly) {
    const RunResult r = RunStrata("validate timestep --solute-refinement 2");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "--solute-refinement")) << r.output;
    EXPECT_TRUE(Contains(r.output, "sampling")) << r.output;
    const RunResult none = RunStrata("validate sampling --realizations 0 --solute-refinement 9");
    EXPECT_EQ(none.exitCode, 2) << none.output;  // outside 1..8
}

/// Out-of-range numbers, NaN and unknown choices stop at parsing, with the option named.
TEST(Cli, BadOptionValuesAreUsageErrorsNamingTheOption) {
    for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
             {"validate hydrostatic --solver sph", "--solver"},
             {"validate hydrostatic --device gpu", "--device"},
             {"validate hydrostatic --cfl nan", "--cfl"},
             {"calibrate --shapes cube,ball", "--shapes"},
             {"calibrate --activation 0.1,-2", "--activation"},
             {"calibrate --target-time nan", "--target-time"}}) {
        const RunResult r = RunStrata(args);
        EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.output;
        EXPECT_TRUE(Contains(r.output, option + ": ")) << args << "\n" << r.output;
    }
}

TEST(Cli, PresetsListNamesEveryBuiltin) {
    const RunResult r = RunStrata("presets list");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* name : {"coastal-arch", "sea-stacks", "layered-mesa", "canyon", "river-bed"})
        EXPECT_TRUE(Contains(r.output, name)) << name << "\n" << r.output;
}

TEST(Cli, PresetsHelpListsTheKeys) {
    const RunResult r = RunStrata("presets --help");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(Contains(r.output, "forces.wave_amplitude")) << r.output;
    EXPECT_TRUE(Contains(r.output, "activation_energy")) << r.output;
}

TEST(Cli, PresetsShowPrintsValuesAndUnits) {
    const RunResult r = RunStrata("presets show coastal-arch");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* part : {"water.level", "m/s^2", "degrees", "m^2/s", "sim.spacing", "bedrock"})
        EXPECT_TRUE(Contains(r.output, part)) << part << "\n" << r.output;
}

TEST(Cli, PresetsShowAppliesOverrides) {
    // --set takes one KEY=VALUE, so the preset may follow it.
    const RunResult r = RunStrata("presets show --set water.level=3.25 coastal-arch --toml");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(Contains(r.output, "level = 3.25")) << r.output;
}

TEST(Cli, PresetsShowReadsAFileItWrote) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / "strata_cli_test_effective.toml";
    const RunResult written = RunStrata("presets show canyon --toml --set seed=99");
    ASSERT_EQ(written.exitCode, 0) << written.output;
    std::ofstream(path) << written.output;
    const RunResult r = RunStrata("presets show '" + path.string() + "' --toml");
    std::filesystem::remove(path);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output, written.output);
}

TEST(Cli, UnknownPresetIsAUsageErrorNamingTheNearest) {
    const RunResult r = RunStrata("presets show coastal-arc");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "coastal-arch")) << r.output;
}

TEST(Cli, UnknownKeyIsAUsageErrorWithASuggestion) {
    const RunResult r = RunStrata("presets show river-bed --set water.levle=3");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, "did you mean 'water.level'?")) << r.output;
}

}  // namespace
}  // namespace strata::test

// `strata info` on the sample terrains (full build: GDAL).
#include <gtest/gtest.h>

#include "tests/cli/run_strata.h"

namespace strata::test {
namespace {

TEST(CliInfo, DescribesAGeoTiffAndRefusesADryPlanWithALevelThatFloodsIt) {
    const RunResult r = RunStrata("info '" STRATA_TERRAINS_DIR
                                  "/kagwene_cameroon_30m_utm32n.tif' --preset coastal-arch "
                                  "--set input.fit=none");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("181 x 149"), std::string::npos) << r.output;
    // coastal-arch's sea at 3.5 m lies 1.2 km below the DEM.
    EXPECT_NE(r.output.find("plan: refused: water.level"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--set water.level="), std::string::npos) << r.output;
}

/// The default: the preset's 1..7 m headland scaled to the DEM's relief, its sea at the same
/// share of that relief (Froude similarity), and a plan that fits.
TEST(CliInfo, FitsTheDefaultPresetToARealDemsRelief) {
    const RunResult r = RunStrata("info '" STRATA_TERRAINS_DIR
                                  "/kagwene_cameroon_30m_utm32n.tif' --preset coastal-arch");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("preset fitted to the terrain's relief: scale"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("preset's 1..7 m"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("plan: refused"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("expected ~"), std::string::npos) << r.output;
}

/// A window as strata erode reads it: the basins and the lake seed in the window's cells (the
/// DEM's largest basin, col 159 row 57, is col 29 row 22 of the window from col 130, row 35).
TEST(CliInfo, PlansARiverDownTheMainStreamOfTheWholeTile) {
    const RunResult r = RunStrata("info '" STRATA_TERRAINS_DIR
                                  "/jacksboro_fault_tn_srtm3.tif' --preset river-bed "
                                  "--set water.fill=river --set water.river_width=400 "
                                  "--set water.river_depth=300 --set water.river_discharge=1e7 "
                                  "--set water.river_bank_width=150 --set sim.erosion_depth=150 "
                                  "--set water.splash_height=100 --set sim.duration=120 "
                                  "--set sim.max_particles=100000");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("river: 1 source (the main river's head"), std::string::npos)
        << r.output;
    // Levees along the banks lower than the water (RiverBanks), and the inflow's reserve.
    EXPECT_NE(r.output.find("9419 wall particles, 5700 river reserve"), std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find("plan: refused"), std::string::npos) << r.output;
}

TEST(CliInfo, PlansALakeInAWindowOfTheInput) {
    const RunResult r = RunStrata("info '" STRATA_TERRAINS_DIR
                                  "/kagwene_cameroon_30m_utm32n.tif' -srcwin 130 35 50 45 "
                                  "--preset river-bed --set water.fill=lake "
                                  "--set water.lake_col=29 --set water.lake_row=22 "
                                  "--set water.lake_level=1645 --set sim.spacing=3");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("50 x 45 cells"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("col 29 row 22: spill height 1648 m"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("lake: seeded at cell (29, 22)"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("plan: refused"), std::string::npos) << r.output;
}

TEST(CliInfo, PlansTheAutoSpacingOfAnInputHeightfield) {
    const RunResult r = RunStrata("info '" STRATA_TERRAINS_DIR
                                  "/kagwene_cameroon_30m_utm32n.tif' --preset coastal-arch "
                                  "--set input.fit=none --set water.level=1400");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    // A third of the 30.7 m cell: the plan fits the CPU's default budget at that spacing.
    EXPECT_NE(r.output.find("sim.spacing auto = 10.2 m"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("expected ~"), std::string::npos) << r.output;
}

TEST(CliInfo, OverridesChangeTheSimGrid) {
    const RunResult r =
        RunStrata("info '" STRATA_TERRAINS_DIR
                  "/kagwene_cameroon_30m_utm32n.tif' --preset canyon "
                  "--set input.fit=none --set sim.spacing=61 --set water.level=1400");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    // 180 x 148 cell spans of 30.70955 m.
    EXPECT_NE(r.output.find("sim grid at sim.spacing 61 m: 90 x 74"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("sim.spacing 61.0 m (set)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("MiB on cpu"), std::string::npos) << r.output;
}

TEST(CliInfo, MissingFileFailsNamingIt) {
    const RunResult r = RunStrata("info missing.tif");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("missing.tif"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace strata::test

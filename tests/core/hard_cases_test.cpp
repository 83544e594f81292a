// The hard cases of issue 6 at CI size, through `strata validate hard-*`'s code: every check of
// a case must pass, except a check marked as a known open problem, which is printed and held
// to its guard (the scene itself still prints FAIL on it).
#include "src/validation/hard_cases.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "src/common/error.h"

namespace strata {
namespace {

void ExpectChecks(const std::string& name) {
    const HardCaseReport r = MeasureHardCaseAtCiSize(name);
    const ValidationResult v = r.ToResult({});
    std::printf("%s%s\n", v.table.c_str(), v.Verdict().c_str());
    ASSERT_FALSE(r.checks.empty()) << name;
    for (const HardCheck& c : r.checks) {
        if (!c.openProblem.empty()) {
            EXPECT_LE(c.value, c.guard) << name << ": open problem got worse: " << c.what;
            continue;
        }
        EXPECT_TRUE(c.pass) << name << ": " << c.what << " = " << c.value << ", target " << c.target
                            << "\n"
                            << v.table;
    }
}

TEST(HardCases, ViolentWavesAgainstACliff) { ExpectChecks("hard-waves"); }

TEST(HardCases, FreeFallingBlockHitsRock) { ExpectChecks("hard-impact"); }

TEST(HardCases, ThinZeroAndInfiniteEnergyStrata) { ExpectChecks("hard-strata"); }

TEST(HardCases, UtmCoordinatesGiveTheOriginsResult) { ExpectChecks("hard-utm"); }

/// Known open problem: nodata columns are open shafts the water pours into (see the scene).
TEST(HardCases, NodataSpikesPitsAndFlatTerrain) { ExpectChecks("hard-terrain"); }

TEST(HardCases, HundredThousandStepsAtRest) { ExpectChecks("hard-long-run"); }

TEST(HardCases, CflEdgeRunsStablyOrStopsWithAnError) { ExpectChecks("hard-cfl-edge"); }

TEST(HardCases, EveryHardCaseIsAValidationScene) {
    int found = 0;
    for (const ValidationScene& s : ValidationScenes())
        found += std::string(s.name).rfind("hard-", 0) == 0;
    EXPECT_EQ(found, 7);
    EXPECT_THROW(MeasureHardCaseAtCiSize("hydrostatic"), UsageError);
}

}  // namespace
}  // namespace strata

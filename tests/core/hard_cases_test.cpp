// The hard cases of issue 6 at CI size, through `strata validate hard-*`'s code: every check of
// a case must pass.
#include "src/validation/hard_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
        EXPECT_TRUE(c.pass) << name << ": " << c.what << " = " << c.value << ", target " << c.target
                            << "\n"
                            << v.table;
    }
}

TEST(HardCases, ViolentWavesAgainstACliff) { ExpectChecks("hard-waves"); }

TEST(HardCases, FreeFallingBlockHitsRock) { ExpectChecks("hard-impact"); }

TEST(HardCases, ThinZeroAndInfiniteEnergyStrata) { ExpectChecks("hard-strata"); }

TEST(HardCases, UtmCoordinatesGiveTheOriginsResult) { ExpectChecks("hard-utm"); }

TEST(HardCases, NodataSpikesPitsAndFlatTerrain) { ExpectChecks("hard-terrain"); }

TEST(HardCases, HundredThousandStepsAtRest) { ExpectChecks("hard-long-run"); }

TEST(HardCases, CflEdgeRunsStablyOrStopsWithAnError) { ExpectChecks("hard-cfl-edge"); }

/// The energy checks count the Tait elastic energy: it must be the work of the clamped pressure,
/// int_rho0^rho max(0, B ((rho'/rho0)^gamma - 1) + p_b) / rho'^2 drho', here by the midpoint
/// rule, with and without a background pressure, above and below rho0.
TEST(HardCases, TaitElasticEnergyIsTheWorkOfThePressure) {
    SphParams sph;
    const double B = sph.Stiffness(), rho0 = sph.restDensity;
    for (double pb : {0.0, 0.3 * B}) {
        sph.backgroundPressure = float(pb);
        for (double r : {0.9, 0.97, 1.0, 1.004, 1.05, 1.2}) {
            const int n = 20000;
            const double a = rho0, b = r * rho0, step = (b - a) / n;
            double work = 0.0;
            for (int k = 0; k < n; ++k) {
                const double rho = a + (k + 0.5) * step;
                const double p = B * (std::pow(rho / rho0, double(sph.gamma)) - 1.0) + pb;
                work += std::max(p, 0.0) / (rho * rho) * step;
            }
            EXPECT_NEAR(TaitElasticEnergy(sph, r * rho0), work,
                        1e-9 * B / rho0 + 1e-6 * std::fabs(work))
                << "r = " << r << ", p_b = " << pb;
        }
    }
    sph.backgroundPressure = 0.0f;
    EXPECT_EQ(TaitElasticEnergy(sph, 0.8 * rho0), 0.0);  // the clamp: no pressure, no work
    EXPECT_GT(TaitElasticEnergy(sph, 1.01 * rho0), 0.0);
}

TEST(HardCases, EveryHardCaseIsAValidationScene) {
    int found = 0;
    for (const ValidationScene& s : ValidationScenes())
        found += std::string(s.name).rfind("hard-", 0) == 0;
    EXPECT_EQ(found, 7);
    EXPECT_THROW(MeasureHardCaseAtCiSize("hydrostatic"), UsageError);
}

}  // namespace
}  // namespace strata

// The dissolution validations (Fig. 4 shapes, Eq. 7 calibration, sampling, resolution, time
// step, layers) at CI size through `strata validate`'s code, and the Eq. 7 fit on known data.
#include <gtest/gtest.h>

#include <cmath>

#include "src/calibrate/calibration.h"
#include "src/calibrate/stirred_tank.h"
#include "src/common/error.h"
#include "src/validation/dissolution_checks.h"
#include "src/validation/validation.h"

namespace strata {
namespace {

TEST(DissolutionFit, RecoversEq7AndInvertsIt) {
    const double alpha = 2.0e4, theta = 0.05;
    std::vector<DissolutionSample> samples;
    for (double s : {4.836, 6.0, 7.958})
        for (double e0 : {0.5e-4, 1.0e-4, 1.5e-4, 2.0e-4})
            samples.push_back({e0, s, std::exp(alpha * e0) / (theta * s)});
    const DissolutionFit fit = FitDissolutionTime(samples);
    EXPECT_NEAR(fit.alpha, alpha, 1e-6 * alpha);
    EXPECT_NEAR(fit.theta, theta, 1e-6 * theta);
    EXPECT_NEAR(fit.r2, 1.0, 1e-9);
    EXPECT_NEAR(fit.Activation(fit.Time(1.2e-4, 5.5), 5.5), 1.2e-4, 1e-10);
}

TEST(DissolutionFit, NeedsTwoEnergiesAndPositiveTimes) {
    EXPECT_THROW(FitDissolutionTime({{1e-4, 6.0, 1.0}, {1e-4, 4.8, 1.2}}), Error);
    EXPECT_THROW(FitDissolutionTime({{1e-4, 6.0, 1.0}, {2e-4, 6.0, 0.0}}), Error);
}

TEST(DissolutionShapes, EqualVolumeAndTheirSurfaces) {
    EXPECT_NEAR(UnitSurfaceArea(RockShape::Sphere), 4.836, 1e-3);
    EXPECT_NEAR(UnitSurfaceArea(RockShape::Cube), 6.0, 1e-9);
    EXPECT_NEAR(UnitSurfaceArea(RockShape::SpikyCube), 7.958, 1e-3);
    EXPECT_NEAR(UnitSurfaceArea(RockShape::Cylinder), 5.536, 1e-3);
    EXPECT_NEAR(UnitSurfaceArea(RockShape::Plate), 8.187, 1e-3);  // 2.8 x 5^(2/3)
    // Unit volume: count a fine corner-centred lattice (the tank's sampling convention).
    const int n = 64;
    for (RockShape shape : {RockShape::Sphere, RockShape::Cube, RockShape::SpikyCube,
                            RockShape::Cylinder, RockShape::Plate}) {
        long inside = 0;
        for (int i = -n; i < n; ++i)
            for (int j = -n; j < n; ++j)
                for (int k = -n; k < n; ++k)
                    inside +=
                        InsideRockShape(shape, {(i + 0.5f) / n, (j + 0.5f) / n, (k + 0.5f) / n});
        EXPECT_NEAR(double(inside) / (double(n) * n * n), 1.0, 0.02) << RockShapeName(shape);
    }
    EXPECT_THROW(ParseRockShape("pyramid"), Error);
}

// The runs the scenes below share, owned by this binary: each case is simulated once.
ShapeRuns& TankRuns() {
    static ShapeRuns runs;
    return runs;
}

// The scenes below share their runs through TankRuns(): the
// sweep of `shapes` (in the rotating tank) is the fit of `calibrate`, and the sphere run at
// kReferenceActivation in the current-and-slosh tank is the baseline of `sampling`,
// `resolution` and `timestep`. `sampling`, `resolution` and `timestep`
// compare means over realizations of the chaotic tank (4 at CI size).
// Measured at CI size (surface model, L/d = 8, the tanks' face filter of one rock length;
// shapes and calibrate in the isotropic rotating tank): shapes R^2 = 0.999 and the order
// T_sphere > T_cube > T_spiky at all 4 E0 (at E0 = 0.2 by 0.3 %: cube 0.949 s, spiky 0.946 s;
// the filter summed particle by particle ties there, 7 of 8 steps), beta = 0.16 (Eq. 6: 1);
// calibrate's held-out plate 8.7 % by the recession law (58.6 % by Eq. 7; target 15 %);
// sampling 1.9 % +- 0.2 % (target 3.4 %); resolution 8 against 4 5.9 % +- 0.5 % (target 10 %);
// timestep 0.04 % +- 0.16 % (3 %). The targets not met stay in the scenes (`strata validate` prints
// FAIL); the tests named RegressionGuard hold the values measured, so a regression fails.
TEST(DissolutionValidation, ShapesFitEq7AndOrder) {
    const ValidationResult r = RunValidationAtCiSize("shapes", &TankRuns());
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    EXPECT_GE(r.value, 0.95) << r.table << r.Verdict();  // R^2
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();       // and the order at every E0
}

// The target itself (15 %), by the recession law: measured 8.7 % at CI size (one realization;
// 7.7 % +- 0.8 % over 3). The plate tests the geometry: a prediction blind to the shape misses
// it by far more than the target, and Eq. 7's 1 / S^beta by 59 %.
TEST(DissolutionValidation, CalibrationPredictsAHeldOutPlate) {
    const ValidationResult r = RunValidationAtCiSize("calibrate", &TankRuns());
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    EXPECT_LE(r.value, 0.15) << r.table << r.Verdict();
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
    EXPECT_GT(r.Figure("rel_error_shape_blind"), 0.15) << r.table;
}

// The target itself (the paper's 3.4 %): measured 1.9 % +- 0.2 % at CI size with the tank's
// face filter of one rock length (9.4 % with the SPH kernel's).
TEST(DissolutionValidation, SoluteSamplingIndependence) {
    const ValidationResult r = RunValidationAtCiSize("sampling", &TankRuns());
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    EXPECT_LE(r.value, 0.034) << r.table << r.Verdict();
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
    EXPECT_GT(r.Figure("standard_error"), 0.0) << "an ensemble of one?";
}

// CI affords L/d = 8 against 4; the target's own comparison, 16 against 8, is in the README
// (7.0 %, one realization; `strata validate resolution`).
TEST(DissolutionValidation, WholeResolutionPreviewConverges) {
    const ValidationResult r = RunValidationAtCiSize("resolution", &TankRuns());
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

// The change of the mean T95 under dt/2 must not be significantly above the 3 % target (CI:
// 4 runs each, 0.04 % +- 0.16 %; the scene's default of 8: 0.18 % +- 0.12 %, session 17).
TEST(DissolutionValidation, TimeStepIndependence) {
    const ValidationResult r = RunValidationAtCiSize("timestep", &TankRuns());
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    const double se = r.Figure("standard_error");
    ASSERT_TRUE(std::isfinite(se)) << r.table;
    EXPECT_LE(r.value, 0.03 + 2.0 * se) << r.table << r.Verdict();
    EXPECT_LE(r.Figure("mean_time_change"),
              0.03 + 2.0 * r.Figure("mean_time_change_standard_error"))
        << r.table << r.Verdict();
}

TEST(DissolutionValidation, WeakLayerRecedesFastest) {
    const ValidationResult r = RunValidationAtCiSize("layers", &TankRuns());
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

}  // namespace
}  // namespace strata

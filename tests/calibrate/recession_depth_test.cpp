// The uniform-recession depth of a lattice rock and the recession law's fit (issue 13).
#include "src/calibrate/recession_depth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/calibrate/calibration.h"
#include "src/common/error.h"

namespace strata {
namespace {

std::vector<Vec3> CubeSites(int n, float d) {
    std::vector<Vec3> sites;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) sites.push_back({x * d, y * d, z * d});
    return sites;
}

// A cube of n^3 sites is n d across; once its faces have receded m spacings, shells 1..m are
// gone: 1 - ((n - 2m) / n)^3 of it. Between whole spacings the shell goes linearly.
TEST(RecessionCurve, ACubeLosesWholeShellsAtWholeSpacings) {
    const int n = 8;
    const float d = 0.25f;
    const RecessionCurve cube(CubeSites(n, d), d);
    for (int m = 0; m <= n / 2; ++m)
        EXPECT_NEAR(cube.FractionAt(m * d), 1.0 - std::pow(double(n - 2 * m) / n, 3), 1e-12) << m;
    const double mid = 0.5 * (cube.FractionAt(d) + cube.FractionAt(2 * d));
    EXPECT_NEAR(cube.FractionAt(1.5 * d), mid, 1e-12);
    for (double f : {0.05, 0.2, 0.5, 0.95}) EXPECT_NEAR(cube.FractionAt(cube.DepthAt(f)), f, 1e-9);
}

// OfShape samples the tank's way (cell centres around a lattice corner): the cube of side L at
// 8 across is the 8^3 lattice.
TEST(RecessionCurve, OfShapeSamplesTheUnitShapeOnItsLattice) {
    const RecessionCurve cube = RecessionCurve::OfShape(RockShape::Cube, 8);
    const RecessionCurve lattice(CubeSites(8, 0.125f), 0.125f);
    for (double f : {0.2, 0.95}) EXPECT_NEAR(cube.DepthAt(f), lattice.DepthAt(f), 1e-9);
}

// Early the depth is f V / S on faces along the lattice (a face at a slant holds fewer sites
// per area in its first shell, so a lattice sphere's first shells go deeper); by 95 % it is the
// shape's thickness: the plate's (0.34 L) is less than half the sphere's (radius 0.62 L).
TEST(RecessionCurve, DepthFollowsSurfaceEarlyAndThicknessLate) {
    for (RockShape shape : {RockShape::Cube, RockShape::Plate}) {
        const RecessionCurve c = RecessionCurve::OfShape(shape, 32);
        const double areaLaw = 0.05 / UnitSurfaceArea(shape);
        EXPECT_NEAR(c.DepthAt(0.05), areaLaw, 0.1 * areaLaw) << RockShapeName(shape);
    }
    const double sphere = RecessionCurve::OfShape(RockShape::Sphere, 32).DepthAt(0.95);
    const double plate = RecessionCurve::OfShape(RockShape::Plate, 32).DepthAt(0.95);
    const double radius = std::cbrt(3.0 / (4.0 * 3.14159265358979));
    EXPECT_NEAR(sphere, radius * (1.0 - std::cbrt(0.05)), 0.05 * radius);
    EXPECT_LT(plate, 0.5 * sphere);
}

TEST(RecessionFit, RecoversTheLawItWasMadeFrom) {
    const double alpha = 9.0, w0 = 0.7;
    std::vector<DissolutionSample> samples;
    for (double depth : {0.1, 0.3})
        for (double e0 : {0.05, 0.1, 0.2})
            samples.push_back({e0, 6.0, depth * std::exp(alpha * e0) / w0, 0.0, depth});
    const RecessionFit fit = FitRecession(samples);
    EXPECT_NEAR(fit.alpha, alpha, 1e-9);
    EXPECT_NEAR(fit.speed, w0, 1e-9);
    EXPECT_NEAR(fit.r2, 1.0, 1e-12);
    EXPECT_NEAR(fit.Activation(fit.Time(0.13, 0.2), 0.2), 0.13, 1e-9);
    EXPECT_NEAR(fit.SpeedAt(0.1), w0 * std::exp(-alpha * 0.1), 1e-12);
    EXPECT_THROW(FitRecession({{0.1, 6.0, 1.0, 0.0, 0.2}, {0.1, 6.0, 2.0, 0.0, 0.1}}), Error);
    EXPECT_THROW(FitRecession({{0.1, 6.0, 1.0, 0.0, 0.2}, {0.2, 6.0, 2.0, 0.0, 0.0}}), Error);
}

}  // namespace
}  // namespace strata

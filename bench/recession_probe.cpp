// strata_recession_probe: does every shape's face recede at one speed? For each shape of the
// rotating tank and each E0, the time T_f to a dissolved fraction f against the depth D_f a face
// receding uniformly must reach to dissolve f of the rock: on the run's own solute lattice and on
// a fine lattice of the exact shape. T_f / D_f the same for every shape: one recession speed.
// Not a test (issue 13).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <vector>

#include "src/calibrate/recession_depth.h"
#include "src/calibrate/stirred_tank.h"

using namespace strata;

int main(int argc, char** argv) {
    CLI::App app{"time to a dissolved fraction against the uniform-recession depth, per shape"};
    int res = 8;
    std::vector<double> fractions{0.2, 0.5, 0.95};
    std::vector<float> e0{0.05f, 0.1f, 0.15f, 0.2f};
    app.add_option("--resolution", res, "fluid particles across L");
    app.add_option("--fractions", fractions, "dissolved fractions")->delimiter(',');
    app.add_option("--activation", e0, "E0 values (m^2/s^2)")->delimiter(',');
    CLI11_PARSE(app, argc, argv);
    ShapeRuns runs;
    const RockShape shapes[] = {RockShape::Sphere, RockShape::Cube, RockShape::SpikyCube,
                                RockShape::Plate};
    for (RockShape shape : shapes) {
        const DissolutionRun& first =
            runs.Run({shape, e0[0], res, 1, 1.0f, Backend::Cpu, 0, kShapeSweepStirring});
        const RecessionCurve sampled(first.rockPos, first.soluteSpacing);
        const RecessionCurve exact = RecessionCurve::OfShape(shape, 32);
        std::printf("%s: %zu particles, S = %.3f\n", RockShapeName(shape), first.RockCount(),
                    UnitSurfaceArea(shape));
        for (double f : fractions)
            std::printf("  f %.2f: D_f sampled %.4f L, exact %.4f L, f/S %.4f L\n", f,
                        sampled.DepthAt(f) / kRockLength, exact.DepthAt(f),
                        f / UnitSurfaceArea(shape));
        for (float e : e0) {
            const DissolutionRun& run =
                runs.Run({shape, e, res, 1, 1.0f, Backend::Cpu, 0, kShapeSweepStirring});
            std::printf("  E0 %.2f:", e);
            for (double f : fractions) {
                const double t = run.TimeToFraction(f);
                std::printf("  T%.0f %.4f s (T/D sampled %.3f, exact %.3f)", 100 * f, t,
                            t / (sampled.DepthAt(f) / kRockLength), t / exact.DepthAt(f));
            }
            std::printf("\n");
        }
        std::fflush(stdout);
    }
}

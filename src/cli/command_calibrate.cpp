// `strata calibrate`: runs the stirred tank for the given shapes and activation energies, fits
// the paper's Eq. 7, T = exp(alpha E0) / (theta S^beta) (beta fitted when the shapes differ),
// and the recession law, T = D exp(alpha E0) / w0 (src/calibrate/calibration.h), and inverts
// them for a target time.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "src/calibrate/calibration.h"
#include "src/calibrate/ensemble.h"
#include "src/calibrate/recession_depth.h"
#include "src/calibrate/stirred_tank.h"
#include "src/cli/commands.h"
#include "src/cli/option_checks.h"
#include "src/common/csv_file.h"
#include "src/common/error.h"

namespace strata::cli {

namespace {

/// What `strata calibrate` was given.
struct CalibrateOptions {
    std::vector<std::string> shapes{"sphere", "cube", "spiky"};
    std::vector<float> activations = SweepActivations();
    int resolution = 8;
    int realizations = 1;
    std::string device = "auto", csv, targetShape = "cube";
    double targetTime = 0.0, surface = 0.0;
};

void AddCalibrateOptions(CLI::App* sub, CalibrateOptions& opts) {
    const std::vector<std::string> shapeNames = {"sphere", "cube", "spiky", "cylinder", "plate"};
    sub->add_option("--shapes", opts.shapes, "Shapes to run (comma-separated)")
        ->delimiter(',')
        ->check(CLI::IsMember(shapeNames))
        ->capture_default_str();
    sub->add_option("--activation", opts.activations, "Activation energies E0 (m^2/s^2)")
        ->delimiter(',')
        ->check(kPositive)
        ->capture_default_str();
    sub->add_option("--resolution", opts.resolution,
                    "Fluid particles across the rock's side L = 0.1 m (even; multiples of 8 "
                    "sample the spiky cube exactly)")
        ->capture_default_str();
    sub->add_option("--realizations", opts.realizations,
                    "Runs per case, each with its own sub-micron start perturbation; T is their "
                    "mean (the stirred tank is chaotic: one run's T95 scatters by ~5 %)")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    AddDeviceOption(sub, opts.device);
    sub->add_option("--target-time", opts.targetTime,
                    "Dissolution time T (s, to 95 % dissolved) to find E0 for")
        ->check(kNonNegative);
    auto* shapeOpt = sub->add_option("--target-shape", opts.targetShape,
                                     "Shape whose surface S the target applies to")
                         ->check(CLI::IsMember(shapeNames))
                         ->capture_default_str();
    sub->add_option("--surface", opts.surface,
                    "S / V^(2/3) of your own rock, instead of --target-shape")
        ->check(kNonNegative)
        ->excludes(shapeOpt);
    sub->add_option(
        "--csv", opts.csv,
        "Write E0, S, T and D (recession depth, units of L) of every run to this CSV file");
}

/// Runs every shape at every E0, printing each T as it comes (unless quiet); throws when a
/// rock did not reach 95 % dissolved.
std::vector<DissolutionSample> MeasureSamples(const CalibrateOptions& opts,
                                              const std::vector<RockShape>& shapes, Backend backend,
                                              bool quiet) {
    ShapeRuns runs;  // one spun-up flow per shape, shared by its E0 values
    std::vector<DissolutionSample> samples;
    for (RockShape shape : shapes)
        for (float e0 : opts.activations) {
            samples.push_back(MeasureDissolutionTimes(runs, {shape}, {e0}, opts.resolution, backend,
                                                      opts.realizations, kShapeSweepStirring)
                                  .front());
            const DissolutionSample& s = samples.back();
            if (!quiet)
                std::cout << "  " << RockShapeName(shape) << "  " << s.surface << "  " << e0 << "  "
                          << Estimate{s.time, s.timeStandardError}.Format() << std::endl;
            if (!std::isfinite(s.time)) {
                std::ostringstream m;
                m << RockShapeName(shape) << " at E0 = " << e0
                  << " did not reach 95 % dissolved within the run: lower --activation";
                throw Error("calibrate", m.str());
            }
        }
    return samples;
}

/// Both fits, and the E0 of the target time by each when one is asked for: by Eq. 7 at the
/// target's S; by the recession law (a face receding at one speed everywhere) at the target
/// shape's recession depth to 95 %, when the target is a shape (a user's S alone does not say
/// how thick the rock is).
void PrintFits(const std::vector<DissolutionSample>& samples, const CalibrateOptions& opts,
               double targetSurface) {
    const DissolutionFit fit = FitDissolutionTime(samples);
    const RecessionFit recession = FitRecession(samples);
    std::cout << "fit (Eq. 7): alpha = " << fit.alpha << " s^2/m^2, beta = " << fit.beta
              << (fit.betaFitted ? "" : " (one surface: Eq. 6's)") << ", theta = " << fit.theta
              << " 1/s, R^2 of log T = " << fit.r2 << " (" << fit.samples << " runs)\n";
    std::cout << "fit (recession law, T = D exp(alpha E0) / w0): alpha = " << recession.alpha
              << " s^2/m^2, w0 = " << recession.speed * kRockLength
              << " m/s, R^2 of log T = " << recession.r2 << "\n";
    if (opts.targetTime <= 0.0) return;
    const auto [lo, hi] = std::minmax_element(opts.activations.begin(), opts.activations.end());
    const auto range = [&](double e0) {
        return e0 < *lo || e0 > *hi ? " (outside the calibrated E0 range)" : "";
    };
    const double e0 = fit.Activation(opts.targetTime, targetSurface);
    std::cout << "E0 = " << e0 << " m^2/s^2 for T = " << opts.targetTime
              << " s at S = " << targetSurface << " by Eq. 7" << range(e0) << std::endl;
    if (opts.surface > 0.0) return;
    const RockShape shape = ParseRockShape(opts.targetShape);
    const double depth =
        RecessionCurve::OfShape(shape, opts.resolution).DepthAt(kDissolvedFraction);
    const double e0d = recession.Activation(opts.targetTime, depth);
    std::cout << "E0 = " << e0d << " m^2/s^2 for T = " << opts.targetTime << " s of the "
              << RockShapeName(shape) << " (D = " << depth << " L to 95 %) by the recession law"
              << range(e0d) << std::endl;
}

/// The command: its option refusals, the runs (and their CSV), then the fit.
void CalibrateAndFit(const CalibrateOptions& opts, bool quiet) {
    if (opts.resolution < 4 || opts.resolution % 2 != 0)
        throw UsageError("--resolution", "must be an even number of at least 4");
    if (opts.shapes.empty()) throw UsageError("--shapes", "give at least one shape");
    std::vector<RockShape> shapes;
    for (const std::string& name : opts.shapes) shapes.push_back(ParseRockShape(name));
    const double targetSurface =
        opts.surface > 0.0 ? opts.surface : UnitSurfaceArea(ParseRockShape(opts.targetShape));
    const Backend backend = ResolveBackend(opts.device);

    std::cout << "calibrate: stirred tank, L/d = " << opts.resolution << ", device "
              << DeviceDescription(backend) << "\n  shape  S(V=1)  E0_m2/s2  T_s\n";
    const std::vector<DissolutionSample> samples = MeasureSamples(opts, shapes, backend, quiet);
    if (!opts.csv.empty()) {
        std::vector<std::vector<double>> rows;
        for (const DissolutionSample& s : samples)
            rows.push_back({s.activation, s.surface, s.time, s.depth});
        WriteCsv(opts.csv, "E0,S,T,D", rows);
    }
    PrintFits(samples, opts, targetSurface);
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, GlobalOptions& global) {
    auto opts = std::make_shared<CalibrateOptions>();
    CLI::App* sub = app.add_subcommand(
        "calibrate",
        "Fit T = exp(alpha E0) / (theta S^beta) in the stirred tank; E0 for a target time");
    AddCalibrateOptions(sub, *opts);
    sub->callback([opts, &global] { CalibrateAndFit(*opts, global.quiet); });
}

}  // namespace strata::cli

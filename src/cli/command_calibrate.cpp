// `strata calibrate`: runs the stirred tank for the given shapes and activation energies, fits
// the paper's Eq. 7, T = exp(alpha E0) / (theta S^beta) (beta fitted when the shapes differ),
// and inverts it for a target time.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "src/calibrate/calibration.h"
#include "src/calibrate/ensemble.h"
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
    sub->add_option("--csv", opts.csv, "Write E0, S and T of every run to this CSV file");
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

/// The fit, and the E0 of the target time at `targetSurface` when one is asked for.
void PrintFit(const DissolutionFit& fit, const CalibrateOptions& opts, double targetSurface) {
    std::cout << "fit: alpha = " << fit.alpha << " s^2/m^2, beta = " << fit.beta
              << (fit.betaFitted ? "" : " (one surface: Eq. 6's)") << ", theta = " << fit.theta
              << " 1/s, R^2 of log T = " << fit.r2 << " (" << fit.samples << " runs)\n";
    if (opts.targetTime > 0.0) {
        const double e0 = fit.Activation(opts.targetTime, targetSurface);
        const auto [lo, hi] = std::minmax_element(opts.activations.begin(), opts.activations.end());
        std::cout << "E0 = " << e0 << " m^2/s^2 for T = " << opts.targetTime
                  << " s at S = " << targetSurface
                  << (e0 < *lo || e0 > *hi ? " (outside the calibrated E0 range)" : "")
                  << std::endl;
    }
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
            rows.push_back({s.activation, s.surface, s.time});
        WriteCsv(opts.csv, "E0,S,T", rows);
    }
    PrintFit(FitDissolutionTime(samples), opts, targetSurface);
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

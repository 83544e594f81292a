// `shapes` and `calibrate`: the paper's Fig. 4 and Eq. 7 used the way a user would.
//
// `shapes`: the paper's Fig. 4. Sphere, cube and spiky cube of equal volume in the same stirred
// water at several activation energies; T(E0, S) against Eq. 7, T = exp(alpha E0) / (theta S),
// and the ordering T_sphere > T_cube > T_spiky that Eq. 6 (T ~ 1/S) implies.
//
// Both run in the isotropic tank (Stirring::Rotating), so no face is favoured by the flow's
// direction. What the `surface` model gives there (measured; README): log T is close to linear
// in E0 (R^2 = 0.988 at L/d = 8, 0.979 at 16), as collision theory's exp(E0 / e) says, and the
// sphere is the slowest at every E0, but the cube is the fastest, ahead of the spiky cube at
// every E0 and resolution (8, 16, 24): the rate follows the water's local energy, highest at
// the cube's edges and lowest in the grooves between the spikes.
#include <cmath>
#include <optional>
#include <sstream>

#include "src/calibrate/calibration.h"
#include "src/calibrate/ensemble.h"
#include "src/calibrate/recession_depth.h"
#include "src/calibrate/stirred_tank.h"
#include "src/common/csv_file.h"
#include "src/validation/dissolution_checks.h"
#include "src/validation/validation.h"

namespace strata {

namespace {
/// Early in a run the area law is geometry's: a face receding at a uniform speed w loses volume
/// at w S(t), and S(t) is still S. Worked out for uniform recession, T_f S / f is the same for
/// the sphere, the cube, the spiky cube and the plate within 2.5 % up to f = 0.2, while at 95 %
/// T measures the inradius: the plate's T S is then 32 % below the sphere's and the cube's. So
/// `shapes` also reports the fit at 20 % dissolved, where T ~ 1 / S must hold if the rate per
/// unit area is the same on every face.
constexpr double kEarlyFraction = 0.2;

/// Whether a took longer than b beyond the standard error of the difference (with one
/// realization there is none to compare with: strictly longer).
bool Slower(const DissolutionSample& a, const DissolutionSample& b) {
    const double se = std::hypot(a.timeStandardError, b.timeStandardError);
    return a.time - b.time > (std::isfinite(se) ? se : 0.0);
}

/// Steps down the order T_sphere > T_cube > T_spiky (samples by shape, then E0) that hold.
int OrderedSteps(const std::vector<DissolutionSample>& s, size_t n) {
    int steps = 0;
    for (size_t j = 0; j < n; ++j) steps += Slower(s[j], s[n + j]) + Slower(s[n + j], s[2 * n + j]);
    return steps;
}

/// The sweep: its shapes, activation energies, resolution, realizations and device, and the
/// runs it makes and recalls.
struct Sweep {
    std::vector<RockShape> shapes;
    std::vector<float> e0;
    int res = 0, k = 0;
    Backend backend = Backend::Cpu;
    ShapeRuns* runs = nullptr;
};

/// The sweep's setting and its rocks, one line per shape (S and particle count).
void WriteShapesHeader(std::ostream& t, const Sweep& sw) {
    t << "shapes: equal-volume rocks (L = " << kRockLength
      << " m) in a stirred tank, L/d = " << sw.res << ", T = time to " << 100 * kDissolvedFraction
      << " % dissolved";
    if (sw.k > 1) t << " (mean +- standard error over " << sw.k << " realizations)";
    t << ", device " << DeviceDescription(sw.backend) << "\n";
    t << "  shape     S(V=1)  particles\n";
    for (RockShape shape : sw.shapes) {
        const DissolutionRun& run =
            sw.runs->Run({shape, sw.e0[0], sw.res, 1, 1.0f, sw.backend, 0, kShapeSweepStirring});
        t << "  " << RockShapeName(shape) << "  " << UnitSurfaceArea(shape) << "  "
          << run.RockCount() << "\n";
    }
}

/// T per shape and E0, measured and from Eq. 7's fit; returns the E0 values at which the whole
/// order T_sphere > T_cube > T_spiky holds.
int WriteTimesTable(std::ostream& t, const std::vector<DissolutionSample>& samples,
                    const DissolutionFit& fit, const std::vector<float>& e0) {
    t << "  E0_m2/s  T_sphere  T_cube  T_spiky   Eq.7: T_sphere  T_cube  T_spiky\n";
    int ordered = 0;
    const size_t n = e0.size();
    for (size_t j = 0; j < n; ++j) {
        ordered += Slower(samples[j], samples[n + j]) && Slower(samples[n + j], samples[2 * n + j]);
        t << "  " << e0[j];
        for (int s = 0; s < 3; ++s) {
            const DissolutionSample& m = samples[s * n + j];
            t << "  " << Estimate{m.time, m.timeStandardError}.Format();
        }
        t << "   ";
        for (int s = 0; s < 3; ++s) t << "  " << fit.Time(e0[j], samples[s * n + j].surface);
        t << "\n";
    }
    return ordered;
}

/// The fit at kDissolvedFraction and how much of the order holds, then the same sweep's fit
/// at kEarlyFraction (returned), where the area law should hold.
DissolutionFit WriteFits(std::ostream& t, const Sweep& sw,
                         const std::vector<DissolutionSample>& samples, const DissolutionFit& fit,
                         int ordered) {
    const size_t n = sw.e0.size();
    t << "  fit of log T = c + alpha E0 - beta log S: alpha = " << fit.alpha
      << " s^2/m^2, beta = " << fit.beta << " (Eq. 6: 1), theta = " << fit.theta
      << " 1/s; R^2 of log T = " << fit.r2 << "\n";
    const RecessionFit recession = FitRecession(samples);
    t << "  recession law, T = D exp(alpha E0) / w0 with D the depth to "
      << 100 * kDissolvedFraction << " % (sphere / cube / spiky: " << samples[0].depth << " / "
      << samples[n].depth << " / " << samples[2 * n].depth << " L): alpha = " << recession.alpha
      << " s^2/m^2, w0 = " << recession.speed << " L/s, R^2 of log T = " << recession.r2 << "\n";
    t << "  T_sphere > T_cube > T_spiky, each step beyond its standard error, at " << ordered
      << " of " << n << " E0 values (" << OrderedSteps(samples, n) << " of " << 2 * n
      << " steps)\n";
    const std::vector<DissolutionSample> early = MeasureDissolutionTimes(
        *sw.runs, sw.shapes, sw.e0, sw.res, sw.backend, sw.k, kShapeSweepStirring, kEarlyFraction);
    const DissolutionFit earlyFit = FitDissolutionTime(early);
    t << "  at " << 100 * kEarlyFraction
      << " % dissolved (the area-law regime): alpha = " << earlyFit.alpha
      << " s^2/m^2, beta = " << earlyFit.beta << ", R^2 = " << earlyFit.r2 << "; order holds at "
      << OrderedSteps(early, n) << " of " << 2 * n << " steps\n";
    return earlyFit;
}

/// The dissolved-fraction series of every run, by shape and E0.
void WriteShapesCsv(const std::string& path, const Sweep& sw) {
    std::vector<std::vector<double>> rows;
    for (size_t s = 0; s < sw.shapes.size(); ++s)
        for (float e : sw.e0) {
            const Ensemble runs = SimulateEnsemble(
                *sw.runs, {sw.shapes[s], e, sw.res, 1, 1.0f, sw.backend, 0, kShapeSweepStirring},
                sw.k);
            for (const std::vector<double>& row : runs.FractionSeries(101))
                rows.push_back({double(s), e, row[0], row[1], row[2]});
        }
    WriteCsv(path, "shape(0=sphere;1=cube;2=spiky),E0,t,mean_dissolved_fraction,standard_error",
             rows);
}
}  // namespace

ValidationResult RunShapes(const ValidationOptions& options) {
    Sweep sw;
    sw.res = SceneResolution(options, "shapes");
    sw.k = SceneRealizations(options, "shapes");
    sw.shapes = {RockShape::Sphere, RockShape::Cube, RockShape::SpikyCube};
    sw.e0 = SweepActivations();
    sw.backend = options.backend;
    sw.runs = &ShapeRunsOf(options);
    const std::vector<DissolutionSample> samples = MeasureDissolutionTimes(
        *sw.runs, sw.shapes, sw.e0, sw.res, sw.backend, sw.k, kShapeSweepStirring);
    bool finished = true;
    for (const DissolutionSample& s : samples) finished = finished && std::isfinite(s.time);

    ValidationResult r;
    r.name = "shapes";
    r.metric = "r2";
    r.target = ">=0.95 and T_sphere>T_cube>T_spiky (beyond the standard error) at every E0";
    std::ostringstream t;
    t.precision(4);
    WriteShapesHeader(t, sw);
    if (!finished) {
        t << "  a rock did not reach " << 100 * kDissolvedFraction << " % within the run\n";
        r.table = t.str();
        return r;
    }
    const DissolutionFit fit = FitDissolutionTime(samples);
    const int ordered = WriteTimesTable(t, samples, fit, sw.e0);
    const DissolutionFit earlyFit = WriteFits(t, sw, samples, fit, ordered);
    t << "  sphere at E0 = " << sw.e0[0] << ": "
      << sw.runs->Run({sw.shapes[0], sw.e0[0], sw.res, 1, 1.0f, sw.backend, 0, kShapeSweepStirring})
             .Describe()
      << "\n";
    r.table = t.str();
    r.value = fit.r2;
    const size_t n = sw.e0.size();
    r.figures = {{"beta", fit.beta},
                 {"ordered", double(ordered)},
                 {"ordered_steps", double(OrderedSteps(samples, n))},
                 {"beta_early", earlyFit.beta}};
    r.pass = fit.r2 >= 0.95 && ordered == int(n);
    if (!options.csvPath.empty()) WriteShapesCsv(options.csvPath, sw);
    return r;
}

namespace {
/// The sweep's three shapes at the time to `fraction` dissolved, fitted by Eq. 7 and by the
/// recession law; each fit inverted for the E0 that should make the plate dissolve in the
/// sweep's geometric-mean time (the centre of the calibrated range), and the plate simulated at
/// that E0.
struct PlatePrediction {
    std::vector<DissolutionSample> samples;
    DissolutionFit fit;
    RecessionFit recession;
    double target = 0.0;  ///< s
    double depth = 0.0;   ///< the plate's recession depth to `fraction` (units of L)
    /// By Eq. 7 (1 / S^beta) and by the recession law (D): E0, the plate's time at it and the
    /// relative error (1 where the sweep did not finish).
    struct Outcome {
        float e0 = 0.0f;
        std::optional<Ensemble> plate;
        Estimate simulated;
        double err = 1.0;
    } bySurface, byDepth;
    /// The error of a prediction blind to the shape (the sweep's mean depth for the plate's):
    /// large when the held-out shape tests the geometry.
    double shapeBlindErr = 0.0;
};

PlatePrediction PredictPlate(const ValidationOptions& options, int res, int k, double fraction) {
    PlatePrediction p;
    p.samples = MeasureDissolutionTimes(
        ShapeRunsOf(options), {RockShape::Sphere, RockShape::Cube, RockShape::SpikyCube},
        SweepActivations(), res, options.backend, k, kShapeSweepStirring, fraction);
    double meanLog = 0.0;
    for (const DissolutionSample& s : p.samples)
        meanLog += std::log(s.time) / double(p.samples.size());
    if (!std::isfinite(meanLog)) return p;
    p.fit = FitDissolutionTime(p.samples);
    p.recession = FitRecession(p.samples);
    p.target = std::exp(meanLog);
    // The plate's rock is the tank's: the fluid cells of the shape at this resolution.
    p.depth = RecessionCurve::OfShape(RockShape::Plate, res).DepthAt(fraction);
    const auto simulate = [&](float e0) {
        PlatePrediction::Outcome o;
        o.e0 = e0;
        o.plate = SimulateEnsemble(
            ShapeRunsOf(options),
            {RockShape::Plate, e0, res, 1, 1.0f, options.backend, 0, kShapeSweepStirring}, k);
        o.simulated = o.plate->TimeToFraction(fraction);
        const double err = std::fabs(o.simulated.mean - p.target) / p.target;
        o.err = std::isfinite(err) ? err : 1.0;
        return o;
    };
    p.bySurface = simulate(float(p.fit.Activation(p.target, UnitSurfaceArea(RockShape::Plate))));
    p.byDepth = simulate(float(p.recession.Activation(p.target, p.depth)));
    // What a fit blind to the shape predicts at the plate's E0: the sweep's mean depth.
    double meanLogDepth = 0.0;
    for (const DissolutionSample& s : p.samples)
        meanLogDepth += std::log(s.depth) / double(p.samples.size());
    const double blind = p.recession.Time(p.byDepth.e0, std::exp(meanLogDepth));
    p.shapeBlindErr = std::fabs(p.byDepth.simulated.mean - blind) / p.byDepth.simulated.mean;
    return p;
}

/// One prediction's line: E0, the plate's simulated time and its error.
void WriteOutcome(std::ostream& t, const char* by, const PlatePrediction& p,
                  const PlatePrediction::Outcome& o) {
    t << "    " << by << ": E0 = " << o.e0 << " m^2/s^2, simulated T = " << o.simulated.Format()
      << " s, rel_error = " << o.err;
    if (std::isfinite(o.simulated.standardError))
        t << " +- " << o.simulated.standardError / p.target;
    t << "\n";
}

/// Both fits of one fraction and what each predicted for the plate.
void WritePrediction(std::ostream& t, double fraction, const PlatePrediction& p) {
    t << "  T = time to " << 100 * fraction << " % dissolved; the plate's target T = " << p.target
      << " s (the sweep's geometric mean)\n";
    t << "    Eq. 7: alpha = " << p.fit.alpha << " s^2/m^2, beta = " << p.fit.beta
      << ", theta = " << p.fit.theta << " 1/s, R^2 of log T = " << p.fit.r2 << "\n";
    t << "    recession law: alpha = " << p.recession.alpha
      << " s^2/m^2, w0 = " << p.recession.speed << " L/s, R^2 of log T = " << p.recession.r2
      << "; sweep depths D = " << p.samples[0].depth << " / "
      << p.samples[SweepActivations().size()].depth << " / "
      << p.samples[2 * SweepActivations().size()].depth
      << " L (sphere / cube / spiky), the plate's " << p.depth << " L\n";
    WriteOutcome(t, "by Eq. 7, S = 8.19", p, p.bySurface);
    WriteOutcome(t, "by the recession law", p, p.byDepth);
    t << "    blind to the shape (the sweep's mean depth): rel_error = " << p.shapeBlindErr << "\n";
}
}  // namespace

// `calibrate`: the sweep's three shapes fitted, the fit inverted for the E0 that should make a
// shape not in the fit dissolve in a target time (the centre of the calibrated range), that shape
// simulated at that E0 and its time compared. The held-out shape is a thin plate (side 5x its
// thickness, lying flat): S = 8.19, 1.3x the sweep's mean surface, and half as deep a recession
// to 95 % dissolved as the cube's, so a fit in which T does not follow the geometry mispredicts
// it. Two fits: Eq. 7 (T ~ 1 / S^beta) and the recession law (T ~ D, recession_depth.h), which
// is what an area law gives at 95 %; the verdict is the recession law's at T95.
ValidationResult RunCalibrate(const ValidationOptions& options) {
    const int res = SceneResolution(options, "calibrate");
    const int k = SceneRealizations(options, "calibrate");
    const PlatePrediction p = PredictPlate(options, res, k, kDissolvedFraction);
    ValidationResult r;
    r.name = "calibrate";
    r.metric = "rel_error";
    r.target = "<=0.15";
    if (!p.byDepth.plate) {
        r.table = "calibrate: a rock of the sweep did not dissolve within the run\n";
        return r;
    }
    std::ostringstream t;
    t.precision(4);
    t << "calibrate: sphere, cube and spiky cube (" << p.samples.size() << " cases x " << k
      << " realizations, L/d = " << res << "), device " << DeviceDescription(options.backend)
      << "; held-out plate\n";
    WritePrediction(t, kDissolvedFraction, p);
    t << "    plate: " << p.byDepth.plate->run(0).Describe() << "\n";
    // The same at kEarlyFraction, where D = f V / S and both fits are area laws.
    const PlatePrediction early = PredictPlate(options, res, k, kEarlyFraction);
    if (early.byDepth.plate) WritePrediction(t, kEarlyFraction, early);
    r.table = t.str();
    r.figures = {{"rel_error_eq7", p.bySurface.err},
                 {"rel_error_shape_blind", p.shapeBlindErr},
                 {"rel_error_early", early.byDepth.err},
                 {"rel_error_early_eq7", early.bySurface.err}};
    r.value = p.byDepth.err;
    r.pass = p.byDepth.err <= 0.15;
    if (!options.csvPath.empty()) {
        WriteCsv(options.csvPath, "t,mean_dissolved_fraction,standard_error",
                 p.byDepth.plate->FractionSeries(101));
    }
    return r;
}

}  // namespace strata

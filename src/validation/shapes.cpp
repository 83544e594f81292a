// `shapes` and `calibrate`: the paper's Fig. 4 and Eq. 7 used the way a user would.
//
// `shapes`: the paper's Fig. 4. Sphere, cube and spiky cube of equal volume in the same stirred
// water at several activation energies; T(E0, S) against Eq. 7, T = exp(alpha E0) / (theta S),
// and the ordering T_sphere > T_cube > T_spiky that Eq. 6 (T ~ 1/S) implies.
//
// What the model gives here (L/d = 8, see the table; measured, not assumed):
// - T(E0) is close to linear with an offset, T ~ 1e4 s/(m^2/s) * (E0 - 0.45e-4 m^2/s) above
//   1e-4, and faster below, where each dissolved particle's hole fills with water that hits its
//   neighbours: log T against E0 is concave, so the exponential of Eq. 5 fits the factor-4 sweep
//   with R^2 of about 0.88, not 0.95. A wider sweep fits it worse.
// - T hardly depends on the shape, and the sphere is the fastest (2-9 %, beyond the standard
//   errors of about 1 % over 3 realizations; one run alone scatters by ~5 %). Eq. 3 counts water
//   running *at* a particle (Eq. 4's v_l), so a rock dissolves at the rate the flow delivers
//   kinetic energy to its upstream and side faces, about its cross-section, not its surface
//   area: the spiky cube's extra faces lie in the sheltered corners between spikes and core, and
//   the lattice sphere's stepped surface exposes more particles per area, each to more water,
//   than the cube's flat faces (its sampled volume is also 6 % below L^3: 480 of 512 cells).
//   A symmetric diagonal slosh instead of the current gave no consistent order either.
#include <cmath>
#include <sstream>

#include "src/validation/calibration.h"
#include "src/validation/dissolution_scene.h"
#include "src/validation/ensemble.h"
#include "src/validation/validation.h"

namespace strata {

ValidationResult RunShapes(const ValidationOptions& options) {
    const int res = SceneResolution(options, "shapes");
    const int k = SceneRealizations(options, "shapes");
    const std::vector<RockShape> shapes = {RockShape::Sphere, RockShape::Cube,
                                           RockShape::SpikyCube};
    const std::vector<float>& e0 = SweepActivations();
    const std::vector<DissolutionSample> samples =
        MeasureDissolutionTimes(shapes, e0, res, options.backend, k);
    bool finished = true;
    for (const DissolutionSample& s : samples) finished = finished && std::isfinite(s.time);

    ValidationResult r;
    r.name = "shapes";
    r.metric = "r2";
    r.target = ">=0.95 and T_sphere>T_cube>T_spiky at every E0";
    std::ostringstream t;
    t.precision(4);
    t << "shapes: equal-volume rocks (L = " << kRockLength << " m) in a stirred tank, L/d = " << res
      << ", T = time to " << 100 * kDissolvedFraction << " % dissolved";
    if (k > 1) t << " (mean +- standard error over " << k << " realizations)";
    t << ", device " << DeviceDescription(options.backend) << "\n";
    t << "  shape     S(V=1)  particles\n";
    for (RockShape shape : shapes) {
        const DissolutionRun& run = SimulateShape({shape, e0[0], res, 1, 1.0f, options.backend});
        t << "  " << RockShapeName(shape) << "  " << UnitSurfaceArea(shape) << "  "
          << run.RockCount() << "\n";
    }
    if (!finished) {
        t << "  a rock did not reach " << 100 * kDissolvedFraction << " % within the run\n";
        r.table = t.str();
        return r;
    }
    const DissolutionFit fit = FitDissolutionTime(samples);
    t << "  E0_m2/s  T_sphere  T_cube  T_spiky   Eq.7: T_sphere  T_cube  T_spiky\n";
    int ordered = 0;
    const size_t n = e0.size();
    for (size_t j = 0; j < n; ++j) {
        const double ts = samples[j].time, tc = samples[n + j].time, tk = samples[2 * n + j].time;
        ordered += ts > tc && tc > tk;
        t << "  " << e0[j];
        for (int s = 0; s < 3; ++s) {
            const DissolutionSample& m = samples[s * n + j];
            t << "  " << Estimate{m.time, m.timeStandardError}.Format();
        }
        t << "   ";
        for (int s = 0; s < 3; ++s) t << "  " << fit.Time(e0[j], samples[s * n + j].surface);
        t << "\n";
    }
    t << "  fit: alpha = " << fit.alpha << " s/m^2, theta = " << fit.theta
      << " 1/s; R^2 of log T = " << fit.r2 << ", R^2 of log(T S) against E0 = " << fit.r2Activation
      << "\n";
    t << "  T_sphere > T_cube > T_spiky at " << ordered << " of " << n << " E0 values\n";
    t << "  sphere at E0 = " << e0[0] << ": "
      << SimulateShape({shapes[0], e0[0], res, 1, 1.0f, options.backend}).Describe() << "\n";
    r.table = t.str();
    r.value = fit.r2;
    r.pass = fit.r2 >= 0.95 && ordered == int(n);
    if (!options.csvPath.empty()) {
        std::vector<std::vector<double>> rows;
        for (size_t s = 0; s < shapes.size(); ++s)
            for (float e : e0) {
                const Ensemble runs =
                    SimulateEnsemble({shapes[s], e, res, 1, 1.0f, options.backend}, k);
                for (const std::vector<double>& row : runs.FractionSeries(101))
                    rows.push_back({double(s), e, row[0], row[1], row[2]});
            }
        WriteCsv(options.csvPath,
                 "shape(0=sphere;1=cube;2=spiky),E0,t,mean_dissolved_fraction,standard_error",
                 rows);
    }
    return r;
}

// `calibrate`: Eq. 7 fitted on the sweep's three shapes, then inverted for the E0 that should
// make a shape not in the fit (a cylinder, height = diameter) dissolve in a target time: the
// centre of the calibrated range. The cylinder is simulated at that E0 and its time compared.
ValidationResult RunCalibrate(const ValidationOptions& options) {
    const int res = SceneResolution(options, "calibrate");
    const int k = SceneRealizations(options, "calibrate");
    const std::vector<DissolutionSample> samples =
        MeasureDissolutionTimes({RockShape::Sphere, RockShape::Cube, RockShape::SpikyCube},
                                SweepActivations(), res, options.backend, k);
    ValidationResult r;
    r.name = "calibrate";
    r.metric = "rel_error";
    r.target = "<=0.15";
    double meanLog = 0.0;
    for (const DissolutionSample& s : samples) meanLog += std::log(s.time) / double(samples.size());
    if (!std::isfinite(meanLog)) {
        r.table = "calibrate: a rock of the sweep did not dissolve within the run\n";
        return r;
    }
    const DissolutionFit fit = FitDissolutionTime(samples);
    const double target = std::exp(meanLog);
    const double surface = UnitSurfaceArea(RockShape::Cylinder);
    const float e0 = float(fit.Activation(target, surface));
    const Ensemble cylinder =
        SimulateEnsemble({RockShape::Cylinder, e0, res, 1, 1.0f, options.backend}, k);
    const Estimate simulated = cylinder.TimeToFraction(kDissolvedFraction);
    const double err = std::fabs(simulated.mean - target) / target;

    std::ostringstream t;
    t.precision(4);
    t << "calibrate: Eq. 7 fitted on sphere, cube and spiky cube (" << samples.size() << " cases x "
      << k << " realizations, L/d = " << res << "), device " << DeviceDescription(options.backend)
      << "\n";
    t << "  fit: alpha = " << fit.alpha << " s/m^2, theta = " << fit.theta
      << " 1/s, R^2 of log T = " << fit.r2 << "\n";
    t << "  held-out cylinder: S = " << surface << ", target T = " << target
      << " s -> E0 = ln(T theta S) / alpha = " << e0 << " m^2/s\n";
    t << "  simulated T = " << simulated.Format() << " s, rel_error = " << err;
    if (std::isfinite(simulated.standardError)) t << " +- " << simulated.standardError / target;
    t << "\n";
    t << "  cylinder: " << cylinder.run(0).Describe() << "\n";
    r.table = t.str();
    r.value = std::isfinite(err) ? err : 1.0;
    r.pass = err <= 0.15;
    if (!options.csvPath.empty()) {
        WriteCsv(options.csvPath, "t,mean_dissolved_fraction,standard_error",
                 cylinder.FractionSeries(101));
    }
    return r;
}

}  // namespace strata

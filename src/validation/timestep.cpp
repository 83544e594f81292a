// `timestep`: the same sphere in the same stirred tank with the time step halved (CFL number,
// force number and dtMax all halved). Eq. 3 accumulates a rate times dt, so the dissolution
// time should not follow the step. A changed step sequence perturbs the chaotic flow like any
// other perturbation, so the times compared are means over realizations, with their standard
// errors.
// Measured (CPU, L/d = 8): T95 change 4.3 % +- 3.0 % over 8 realizations, 1.4 % +- 1.5 % over
// 32 (13 min): within the 3 % target once the ensemble resolves it.
#include <cmath>
#include <sstream>

#include "src/calibrate/ensemble.h"
#include "src/calibrate/stirred_tank.h"
#include "src/validation/dissolution_checks.h"
#include "src/validation/validation.h"

namespace strata {

namespace {
/// |b - a| / a and its standard error (independent ensembles, first order).
Estimate RelativeChange(const Estimate& a, const Estimate& b) {
    const double change = std::fabs(b.mean - a.mean) / a.mean;
    const double se =
        std::hypot(a.standardError, b.standardError) / a.mean;  // NaN with one realization
    return {change, se};
}
}  // namespace

ValidationResult RunTimestep(const ValidationOptions& options) {
    const int res = SceneResolution(options, "timestep");
    const int k = SceneRealizations(options, "timestep");
    auto ensemble = [&](float dtScale) {
        return SimulateEnsemble(
            ShapeRunsOf(options),
            {RockShape::Sphere, kReferenceActivation, res, 1, dtScale, options.backend}, k);
    };
    const Ensemble base = ensemble(1.0f), half = ensemble(0.5f);
    const Estimate change = RelativeChange(base.TimeToFraction(kDissolvedFraction),
                                           half.TimeToFraction(kDissolvedFraction));
    const Estimate meanChange = RelativeChange(base.MeanTimeOfFirst(kDissolvedFraction),
                                               half.MeanTimeOfFirst(kDissolvedFraction));
    const EnsembleDifference curves = MaxMeanFractionDifference(base, half);

    ValidationResult r;
    r.name = "timestep";
    std::ostringstream t;
    t << "timestep: sphere at E0 = " << kReferenceActivation
      << " m^2/s in the stirred tank, L/d = " << res << ", dt and dt/2, " << k
      << " realizations each, device " << DeviceDescription(options.backend) << "\n";
    t << CompareEnsembles("dt  ", base, "dt/2", half);
    t << "  T95 change = " << change.Format() << "; mean dissolution time of the first 95 %: dt "
      << base.MeanTimeOfFirst(kDissolvedFraction).Format() << " s, dt/2 "
      << half.MeanTimeOfFirst(kDissolvedFraction).Format() << " s (change " << meanChange.Format()
      << "); max |mean dissolved fraction difference| = " << curves.value << "\n";
    r.table = t.str();
    r.metric = "rel_change_T95";
    r.value = std::isfinite(change.mean) ? change.mean : 1.0;
    r.target = "<=0.03";
    r.figures = {{"standard_error", change.standardError},
                 {"mean_time_change", meanChange.mean},
                 {"mean_time_change_standard_error", meanChange.standardError}};
    r.pass = r.value <= 0.03;
    if (!options.csvPath.empty()) WriteEnsemblePairCsv(options.csvPath, base, half);
    return r;
}

}  // namespace strata

// `resolution`: the whole scene 2x coarser, fluid and solute together (a user's preview), in
// the same stirred tank; the dissolved volume fraction is compared over the whole run. Unlike
// the solute alone (`sampling`), this changes the kernel support h, the flow's resolution and
// the filter width of the water velocity the dissolution sees.
// Measured (CPU, one realization each, `surface` model): L/d 16 against 8: 7.0 % (T50 0.223
// against 0.200 s, T95 0.514 against 0.460 s); the `paper` model gave 61 % for 8 against 4
// (T95 0.13 against 0.48 s) and did not converge.
#include <sstream>

#include "src/calibrate/ensemble.h"
#include "src/calibrate/stirred_tank.h"
#include "src/validation/dissolution_checks.h"
#include "src/validation/validation.h"

namespace strata {

ValidationResult RunResolution(const ValidationOptions& options) {
    const int res = SceneResolution(options, "resolution");
    const int k = SceneRealizations(options, "resolution");
    const Ensemble full = SimulateEnsemble(
        ShapeRunsOf(options),
        {RockShape::Sphere, kReferenceActivation, res, 1, 1.0f, options.backend}, k);
    const Ensemble preview = SimulateEnsemble(
        ShapeRunsOf(options),
        {RockShape::Sphere, kReferenceActivation, res / 2, 1, 1.0f, options.backend}, k);
    std::ostringstream header;
    header << "resolution: sphere at E0 = " << kReferenceActivation
           << " m^2/s in the stirred tank, L/d = " << res << " and " << res / 2 << ", " << k
           << " realizations each";
    return FractionDifferenceVerdict("resolution", header.str(), "L/d=" + std::to_string(res), full,
                                     "L/d=" + std::to_string(res / 2), preview, 0.10, options);
}

}  // namespace strata

// `resolution`: the whole scene 2x coarser, fluid and solute together (a user's preview), in
// the same stirred tank; the dissolved volume fraction is compared over the whole run. Unlike
// the solute alone (`sampling`), this changes the kernel support h that Eq. 3 sums over.
// Measured (CPU): T95 = 0.144 / 0.47 / 1.79 s at L/d = 4 / 8 / 12. The support alone would give
// x1.5 from 8 to 12; the rest is the resolved flow: the velocity towards a wall vanishes at the
// wall, so a finer kernel sees slower water. Rescaling Eq. 3 by (h_ref/h)^k with k = 1..3 did
// not collapse the three (README, Validation), so no such factor is applied.
#include <sstream>

#include "src/validation/dissolution_scene.h"
#include "src/validation/ensemble.h"
#include "src/validation/validation.h"

namespace strata {

ValidationResult RunResolution(const ValidationOptions& options) {
    const int res = SceneResolution(options, "resolution");
    const int k = SceneRealizations(options, "resolution");
    const Ensemble full = SimulateEnsemble(
        {RockShape::Sphere, kReferenceActivation, res, 1, 1.0f, options.backend}, k);
    const Ensemble preview = SimulateEnsemble(
        {RockShape::Sphere, kReferenceActivation, res / 2, 1, 1.0f, options.backend}, k);
    std::ostringstream header;
    header << "resolution: sphere at E0 = " << kReferenceActivation
           << " m^2/s in the stirred tank, L/d = " << res << " and " << res / 2 << ", " << k
           << " realizations each";
    return FractionDifferenceVerdict("resolution", header.str(), "L/d=" + std::to_string(res), full,
                                     "L/d=" + std::to_string(res / 2), preview, 0.10, options);
}

}  // namespace strata

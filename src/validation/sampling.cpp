// `sampling`: the paper's Sec. 4.2. The same sphere with its solute sampled at two spacings 2x
// apart (the fluid unchanged, DissolutionParams::soluteSpacing set to each), in the same stirred
// water; the dissolved volume fraction is compared over the whole run (paper: at most 3.4 %).
#include <sstream>

#include "src/validation/dissolution_scene.h"
#include "src/validation/validation.h"

namespace strata {

ValidationResult RunSampling(const ValidationOptions& options) {
    const int res = SceneResolution(options, "sampling");
    const DissolutionRun& coarse =
        SimulateShape({RockShape::Sphere, kReferenceActivation, res, 1, 1.0f, options.backend});
    const DissolutionRun& fine =
        SimulateShape({RockShape::Sphere, kReferenceActivation, res, 2, 1.0f, options.backend});
    std::ostringstream header;
    header << "sampling: sphere at E0 = " << kReferenceActivation
           << " m^2/s in the stirred tank, L/d = " << res << ", solute spacing d and d/2";
    return FractionDifferenceVerdict("sampling", header.str(), "solute_d  ", coarse, "solute_d/2",
                                     fine, 0.02, options);
}

}  // namespace strata

// `sampling`: the paper's Sec. 4.2. The same sphere with its solute sampled at two spacings 2x
// apart (the fluid unchanged, DissolutionParams::soluteSpacing set to each; both rocks fill the
// same fluid-lattice cells, so they have the same volume), in the same stirred water; the mean
// dissolved volume fraction over the realizations is compared over the whole run (paper: at
// most 3.4 %, one run each).
//
// Measured (L/d = 8, CPU, 8 realizations each): solute d against d/2 11.4 % +- 1.4 %, the finer
// rock slower (T50 0.160 +- 0.002 s against 0.190 +- 0.002 s); d/2 against d/4
// (`--solute-refinement 2`) 4.6 % +- 1.2 % (T50 0.190 against 0.198 +- 0.004 s). The
// difference falls 2.5x per halving of the solute spacing and the T50 shift 4x (19 % then
// 4.7 %): the solute at the fluid spacing is not converged (about 20 % fast at T50); at that
// rate d/4 against d/8 would reach about 2 % (not run: 245,760 rock particles).
#include <sstream>

#include "src/validation/dissolution_scene.h"
#include "src/validation/ensemble.h"
#include "src/validation/validation.h"

namespace strata {

ValidationResult RunSampling(const ValidationOptions& options) {
    const int res = SceneResolution(options, "sampling");
    const int k = SceneRealizations(options, "sampling");
    const int n = options.soluteRefinement;
    const Ensemble coarse = SimulateEnsemble(
        {RockShape::Sphere, kReferenceActivation, res, n, 1.0f, options.backend}, k);
    const Ensemble fine = SimulateEnsemble(
        {RockShape::Sphere, kReferenceActivation, res, 2 * n, 1.0f, options.backend}, k);
    const std::string a = n == 1 ? "d" : "d/" + std::to_string(n);
    const std::string b = "d/" + std::to_string(2 * n);
    std::ostringstream header;
    header << "sampling: sphere at E0 = " << kReferenceActivation
           << " m^2/s in the stirred tank, L/d = " << res << ", solute spacing " << a << " and "
           << b << " (fluid d), " << k << " realizations each";
    return FractionDifferenceVerdict("sampling", header.str(), "solute_" + a, coarse, "solute_" + b,
                                     fine, 0.02, options);
}

}  // namespace strata

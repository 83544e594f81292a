// `sampling`: the paper's Sec. 4.2. The same sphere with its solute sampled at two spacings 2x
// apart (the fluid unchanged, DissolutionParams::soluteSpacing set to each; both rocks fill the
// same fluid-lattice cells, so they have the same volume), in the same stirred water; the mean
// dissolved volume fraction over the realizations is compared over the whole run (paper: at
// most 3.4 %, one run each).
//
// Measured (L/d = 8, CPU, 4 realizations each, `surface` model): solute d against d/2 9.4 % +-
// 0.7 %, the finer rock faster early on (T50 0.194 against 0.162 s; T95 0.452 against 0.428 s).
// The `paper` model gave 11.4 % +- 1.4 % (8 realizations) with the finer rock slower.
#include <sstream>

#include "src/calibrate/ensemble.h"
#include "src/calibrate/stirred_tank.h"
#include "src/validation/dissolution_checks.h"
#include "src/validation/validation.h"

namespace strata {

ValidationResult RunSampling(const ValidationOptions& options) {
    const int res = SceneResolution(options, "sampling");
    const int k = SceneRealizations(options, "sampling");
    const int n = options.soluteRefinement;
    const Ensemble coarse = SimulateEnsemble(
        ShapeRunsOf(options),
        {RockShape::Sphere, kReferenceActivation, res, n, 1.0f, options.backend}, k);
    const Ensemble fine = SimulateEnsemble(
        ShapeRunsOf(options),
        {RockShape::Sphere, kReferenceActivation, res, 2 * n, 1.0f, options.backend}, k);
    const std::string a = n == 1 ? "d" : "d/" + std::to_string(n);
    const std::string b = "d/" + std::to_string(2 * n);
    std::ostringstream header;
    header << "sampling: sphere at E0 = " << kReferenceActivation
           << " m^2/s in the stirred tank, L/d = " << res << ", solute spacing " << a << " and "
           << b << " (fluid d), " << k << " realizations each";
    return FractionDifferenceVerdict("sampling", header.str(), "solute_" + a, coarse, "solute_" + b,
                                     fine, 0.034, options);
}

}  // namespace strata

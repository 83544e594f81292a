// Eq. 5-7 of the dissolution paper: fit T = exp(alpha E0) / (theta S^beta) to measured
// dissolution times (the paper's Eq. 6 has beta = 1; the fit measures it), and invert it for the
// activation energy that gives a target time.
#pragma once

#include <vector>

namespace strata {

/// One measured dissolution: activation energy E0, surface area S (of the unit-volume shape,
/// S / V^(2/3) as in the paper's Fig. 4) and dissolution time T (s).
struct DissolutionSample {
    double activation = 0.0;
    double surface = 0.0;
    double time = 0.0;
    double timeStandardError = 0.0;  ///< of a mean over realizations (NaN for one run)
};

/// T = exp(alpha E0) / (theta S^beta), fitted by least squares on
/// log T = alpha E0 - beta log S - log theta.
struct DissolutionFit {
    double alpha = 0.0;  ///< the unit of E0 inverted (s^2/m^2 for the surface model)
    double theta = 0.0;  ///< 1/s
    /// The surface exponent: fitted when the samples hold two or more surfaces, else Eq. 6's 1.
    double beta = 1.0;
    bool betaFitted = false;
    /// Coefficient of determination of the fitted log T over all samples (shapes and E0 values).
    double r2 = 0.0;
    int samples = 0;

    /// Eq. 7: the dissolution time of a shape of surface S at activation energy E0.
    double Time(double activation, double surface) const;
    /// Eq. 7 inverted: E0 = ln(T theta S^beta) / alpha.
    double Activation(double time, double surface) const;
};

/// Least-squares fit of Eq. 7 (beta free with two or more surfaces); throws strata::Error with
/// fewer than two distinct E0 values or a non-positive time or surface.
DissolutionFit FitDissolutionTime(const std::vector<DissolutionSample>& samples);

}  // namespace strata

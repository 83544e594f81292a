// Eq. 5-7 of the dissolution paper: fit T = exp(alpha E0) / (theta S) to measured dissolution
// times, and invert it for the activation energy that gives a target time.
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

/// T = exp(alpha E0) / (theta S), fitted by least squares on log T = alpha E0 - log theta - log S.
struct DissolutionFit {
    double alpha = 0.0;  ///< 1 / (m^2/s): the unit of E0 inverted
    double theta = 0.0;  ///< 1/s
    /// Coefficient of determination of the fitted log T over all samples (shapes and E0 values).
    double r2 = 0.0;
    /// The same for log(T S) against E0 alone: how exponential T(E0) is once Eq. 6's 1/S is
    /// divided out (lower than r2, which also credits the model with the spread between shapes).
    double r2Activation = 0.0;
    int samples = 0;

    /// Eq. 7: the dissolution time of a shape of surface S at activation energy E0.
    double Time(double activation, double surface) const;
    /// Eq. 7 inverted: E0 = ln(T theta S) / alpha.
    double Activation(double time, double surface) const;
};

/// Least-squares fit of Eq. 7; throws strata::Error with fewer than two distinct E0 values or a
/// non-positive time or surface.
DissolutionFit FitDissolutionTime(const std::vector<DissolutionSample>& samples);

}  // namespace strata

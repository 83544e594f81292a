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
    /// How deep (units of L) the rock's faces must recede, at one speed everywhere, to dissolve
    /// the fraction T measures, on the rock's own lattice (RecessionCurve); 0 where unknown.
    double depth = 0.0;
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

/// Eq. 6's area law integrated over the whole dissolution instead of its start: every face
/// recedes at one speed w = w0 exp(-alpha E0), so the time to a dissolved fraction is
/// T = D exp(alpha E0) / w0 with D the recession depth to that fraction (recession_depth.h).
/// Early on D = f V / S and this is Eq. 7 with beta = 1; by 95 % D follows the shape's
/// thickness (a thin plate's faces meet at half its thickness), which 1 / S does not.
struct RecessionFit {
    double alpha = 0.0;  ///< s^2/m^2, as Eq. 7's
    double speed = 0.0;  ///< w0: the faces' recession speed at E0 = 0, in L/s
    double r2 = 0.0;     ///< of the fitted log T over all samples
    int samples = 0;

    /// The time to the fraction whose recession depth is `depth` (units of L).
    double Time(double activation, double depth) const;
    /// The inverse: E0 = ln(T w0 / D) / alpha.
    double Activation(double time, double depth) const;
    /// The recession speed at E0 (L/s).
    double SpeedAt(double activation) const;
};

/// Least-squares fit of log T - log D = alpha E0 - log w0; throws strata::Error with fewer than
/// two distinct E0 values or a non-positive time or depth.
RecessionFit FitRecession(const std::vector<DissolutionSample>& samples);

}  // namespace strata

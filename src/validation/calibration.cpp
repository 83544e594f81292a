// Least-squares fit of the paper's Eq. 7 and its inverse.
#include "src/validation/calibration.h"

#include <cmath>
#include <set>

#include "src/common/error.h"

namespace strata {

double DissolutionFit::Time(double activation, double surface) const {
    return std::exp(alpha * activation) / (theta * surface);
}

double DissolutionFit::Activation(double time, double surface) const {
    return std::log(time * theta * surface) / alpha;
}

DissolutionFit FitDissolutionTime(const std::vector<DissolutionSample>& samples) {
    std::set<double> energies;
    for (const DissolutionSample& s : samples) {
        if (!(s.time > 0.0) || !(s.surface > 0.0))
            throw Error("calibration", "dissolution times and surface areas must be positive");
        energies.insert(s.activation);
    }
    if (energies.size() < 2)
        throw Error("calibration", "the fit needs at least two different activation energies");
    // y = log(T S) = alpha E0 + b with b = -log theta: an ordinary straight-line fit.
    const double n = double(samples.size());
    double mx = 0, my = 0, mlogT = 0;
    for (const DissolutionSample& s : samples) {
        mx += s.activation / n;
        my += std::log(s.time * s.surface) / n;
        mlogT += std::log(s.time) / n;
    }
    double sxx = 0, sxy = 0;
    for (const DissolutionSample& s : samples) {
        sxx += (s.activation - mx) * (s.activation - mx);
        sxy += (s.activation - mx) * (std::log(s.time * s.surface) - my);
    }
    DissolutionFit fit;
    fit.samples = int(samples.size());
    fit.alpha = sxy / sxx;
    const double b = my - fit.alpha * mx;
    fit.theta = std::exp(-b);
    double residual = 0, totalY = 0, totalLogT = 0;
    for (const DissolutionSample& s : samples) {
        const double y = std::log(s.time * s.surface);
        const double r = y - (fit.alpha * s.activation + b);  // = residual of log T
        residual += r * r;
        totalY += (y - my) * (y - my);
        totalLogT += (std::log(s.time) - mlogT) * (std::log(s.time) - mlogT);
    }
    fit.r2 = totalLogT > 0 ? 1.0 - residual / totalLogT : 1.0;
    fit.r2Activation = totalY > 0 ? 1.0 - residual / totalY : 1.0;
    return fit;
}

}  // namespace strata

// Least-squares fit of the paper's Eq. 7 and its inverse.
#include "src/calibrate/calibration.h"

#include <cmath>
#include <set>

#include "src/common/error.h"

namespace strata {

namespace {
/// R^2 of a fit's log T (`logTime` of a sample) over the samples' measured log T.
template <typename LogTime>
double RSquaredOfLogTime(const std::vector<DissolutionSample>& samples, LogTime logTime) {
    double mean = 0;
    for (const DissolutionSample& s : samples) mean += std::log(s.time) / double(samples.size());
    double residual = 0, total = 0;
    for (const DissolutionSample& s : samples) {
        const double y = std::log(s.time), r = y - logTime(s);
        residual += r * r;
        total += (y - mean) * (y - mean);
    }
    return total > 0 ? 1.0 - residual / total : 1.0;
}
}  // namespace

double DissolutionFit::Time(double activation, double surface) const {
    return std::exp(alpha * activation) / (theta * std::pow(surface, beta));
}

double DissolutionFit::Activation(double time, double surface) const {
    return std::log(time * theta * std::pow(surface, beta)) / alpha;
}

DissolutionFit FitDissolutionTime(const std::vector<DissolutionSample>& samples) {
    std::set<double> energies, surfaces;
    for (const DissolutionSample& s : samples) {
        if (!(s.time > 0.0) || !(s.surface > 0.0))
            throw Error("calibration", "dissolution times and surface areas must be positive");
        energies.insert(s.activation);
        surfaces.insert(s.surface);
    }
    if (energies.size() < 2)
        throw Error("calibration", "the fit needs at least two different activation energies");
    // y = log T = alpha x1 - beta x2 + c with x1 = E0, x2 = log S: ordinary least squares on the
    // centred data (the 2 x 2 normal equations); with one surface beta stays Eq. 6's 1.
    const double n = double(samples.size());
    double m1 = 0, m2 = 0, my = 0;
    for (const DissolutionSample& s : samples) {
        m1 += s.activation / n;
        m2 += std::log(s.surface) / n;
        my += std::log(s.time) / n;
    }
    double s11 = 0, s12 = 0, s22 = 0, s1y = 0, s2y = 0;
    for (const DissolutionSample& s : samples) {
        const double d1 = s.activation - m1, d2 = std::log(s.surface) - m2;
        const double dy = std::log(s.time) - my;
        s11 += d1 * d1;
        s12 += d1 * d2;
        s22 += d2 * d2;
        s1y += d1 * dy;
        s2y += d2 * dy;
    }
    DissolutionFit fit;
    fit.samples = int(samples.size());
    fit.betaFitted = surfaces.size() >= 2;
    if (fit.betaFitted) {
        const double det = s11 * s22 - s12 * s12;
        fit.alpha = (s22 * s1y - s12 * s2y) / det;
        fit.beta = -(s11 * s2y - s12 * s1y) / det;
    } else {
        fit.alpha = (s1y + s12) / s11;  // y + x2 = alpha x1 + c (beta = 1)
    }
    const double c = my - fit.alpha * m1 + fit.beta * m2;
    fit.theta = std::exp(-c);
    fit.r2 = RSquaredOfLogTime(samples, [&](const DissolutionSample& s) {
        return fit.alpha * s.activation - fit.beta * std::log(s.surface) + c;
    });
    return fit;
}

double RecessionFit::Time(double activation, double depth) const {
    return depth * std::exp(alpha * activation) / speed;
}

double RecessionFit::Activation(double time, double depth) const {
    return std::log(time * speed / depth) / alpha;
}

double RecessionFit::SpeedAt(double activation) const {
    return speed * std::exp(-alpha * activation);
}

RecessionFit FitRecession(const std::vector<DissolutionSample>& samples) {
    std::set<double> energies;
    for (const DissolutionSample& s : samples) {
        if (!(s.time > 0.0) || !(s.depth > 0.0))
            throw Error("calibration", "dissolution times and recession depths must be positive");
        energies.insert(s.activation);
    }
    if (energies.size() < 2)
        throw Error("calibration", "the fit needs at least two different activation energies");
    // y = log(T / D) = alpha E0 + c: a straight line by least squares, c = -log w0.
    const double n = double(samples.size());
    double mx = 0, my = 0;
    for (const DissolutionSample& s : samples) {
        mx += s.activation / n;
        my += std::log(s.time / s.depth) / n;
    }
    double sxx = 0, sxy = 0;
    for (const DissolutionSample& s : samples) {
        sxx += (s.activation - mx) * (s.activation - mx);
        sxy += (s.activation - mx) * (std::log(s.time / s.depth) - my);
    }
    RecessionFit fit;
    fit.samples = int(samples.size());
    fit.alpha = sxy / sxx;
    fit.speed = std::exp(fit.alpha * mx - my);
    fit.r2 = RSquaredOfLogTime(samples, [&](const DissolutionSample& s) {
        return std::log(fit.Time(s.activation, s.depth));
    });
    return fit;
}

}  // namespace strata

// Ensemble statistics of dissolution runs: means, standard errors, the largest difference.
#include "src/calibrate/ensemble.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "src/calibrate/recession_depth.h"
#include "src/common/error.h"
#include "src/common/format_number.h"

namespace strata {

std::string Estimate::Format() const {
    return FormatNumber(mean, 4) +
           (std::isfinite(standardError) ? " +- " + FormatNumber(standardError, 4) : "");
}

Estimate EstimateOf(const std::vector<double>& values) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (values.empty()) return {nan, nan};
    double sum = 0.0;
    for (double v : values) sum += v;
    const double n = double(values.size());
    const double mean = sum / n;
    if (values.size() < 2) return {mean, nan};
    double squares = 0.0;
    for (double v : values) squares += (v - mean) * (v - mean);
    return {mean, std::sqrt(squares / (n - 1.0) / n)};
}

Ensemble::Ensemble(std::vector<const DissolutionRun*> runs) : runs_(std::move(runs)) {
    if (runs_.empty()) throw Error("ensemble", "an ensemble needs at least one run");
}

double Ensemble::EndTime() const {
    double end = runs_[0]->endTime;
    for (const DissolutionRun* r : runs_) end = std::min(end, r->endTime);
    return end;
}

template <typename Statistic>
Estimate Ensemble::Over(Statistic statistic) const {
    std::vector<double> v;
    for (const DissolutionRun* r : runs_) v.push_back(statistic(*r));
    return EstimateOf(v);
}

Estimate Ensemble::FractionAt(double t) const {
    return Over([t](const DissolutionRun& r) { return r.FractionAt(t); });
}

Estimate Ensemble::TimeToFraction(double f) const {
    return Over([f](const DissolutionRun& r) { return r.TimeToFraction(f); });
}

Estimate Ensemble::MeanTimeOfFirst(double f) const {
    return Over([f](const DissolutionRun& r) { return r.MeanTimeOfFirst(f); });
}

double Ensemble::RealizationSpread() const {
    if (runs_.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    int pairs = 0;
    for (size_t i = 0; i < runs_.size(); ++i)
        for (size_t j = i + 1; j < runs_.size(); ++j, ++pairs)
            sum += MaxMeanFractionDifference(Ensemble({runs_[i]}), Ensemble({runs_[j]})).value;
    return sum / double(pairs);
}

std::vector<std::vector<double>> Ensemble::FractionSeries(int samples) const {
    std::vector<std::vector<double>> rows;
    const double end = EndTime();
    for (int k = 0; k < samples; ++k) {
        const double t = end * k / double(samples - 1);
        const Estimate f = FractionAt(t);
        rows.push_back({t, f.mean, f.standardError});
    }
    return rows;
}

std::vector<double> Ensemble::StepTimes() const {
    const double end = EndTime();
    std::vector<double> times;
    for (const DissolutionRun* r : runs_)
        for (double t : r->seriesTime)
            if (t <= end) times.push_back(t);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

Ensemble SimulateEnsemble(ShapeRuns& runs, ShapeCase c, int count) {
    if (count < 1) throw UsageError("--realizations", "needs at least 1 realization");
    std::vector<const DissolutionRun*> realizations;
    for (int k = 0; k < count; ++k) {
        c.realization = k;
        realizations.push_back(&runs.Run(c));
    }
    return Ensemble(std::move(realizations));
}

std::vector<DissolutionSample> MeasureDissolutionTimes(
    ShapeRuns& runs, const std::vector<RockShape>& shapes, const std::vector<float>& activations,
    int resolution, Backend backend, int realizations, Stirring stirring, double fraction) {
    std::vector<DissolutionSample> samples;
    for (RockShape shape : shapes)
        for (float e0 : activations) {
            ShapeCase c;
            c.shape = shape;
            c.activation = e0;
            c.resolution = resolution;
            c.backend = backend;
            c.stirring = stirring;
            const Ensemble e = SimulateEnsemble(runs, c, realizations);
            const Estimate t = e.TimeToFraction(fraction);
            const DissolutionRun& run = e.run(0);  // realizations share their rock
            const double depth =
                RecessionCurve(run.rockPos, run.soluteSpacing).DepthAt(fraction) / kRockLength;
            samples.push_back({e0, UnitSurfaceArea(shape), t.mean, t.standardError, depth});
        }
    return samples;
}

EnsembleDifference MaxMeanFractionDifference(const Ensemble& a, const Ensemble& b) {
    // Both means are right-continuous step functions: the largest gap opens at one of their
    // steps.
    EnsembleDifference worst;
    const double end = std::min(a.EndTime(), b.EndTime());
    for (const Ensemble* e : {&a, &b})
        for (double t : e->StepTimes()) {
            if (t > end) break;
            const Estimate fa = a.FractionAt(t), fb = b.FractionAt(t);
            const double d = std::fabs(fa.mean - fb.mean);
            if (d > worst.value)
                worst = {d, t,
                         std::sqrt(fa.standardError * fa.standardError +
                                   fb.standardError * fb.standardError)};
        }
    return worst;
}

}  // namespace strata

// Ensembles of dissolution runs. The stirred tank is chaotic: moving one fluid particle by
// 1e-5 m (0.08 % of the spacing) at the start moves the sphere's T95 by 11 % and its
// dissolved-fraction curve by up to 4.6 % (L/d = 8, measured). One run is therefore one sample
// of the dissolution, and a comparison of two cases is only as good as the spread of their
// realizations: the dissolution checks compare ensemble means and print the standard error.
#pragma once

#include <string>
#include <vector>

#include "src/calibrate/stirred_tank.h"

namespace strata {

/// A mean with its standard error (NaN with one sample).
struct Estimate {
    double mean = 0.0;
    double standardError = 0.0;
    /// "mean +- se" (or just the mean with one sample).
    std::string Format() const;
};

/// The mean and standard error of the mean of values (NaN mean for an empty set).
Estimate EstimateOf(const std::vector<double>& values);

/// Realizations of one case: the same scene, each with its own sub-micron start perturbation.
class Ensemble {
  public:
    explicit Ensemble(std::vector<const DissolutionRun*> runs);

    size_t size() const { return runs_.size(); }
    const DissolutionRun& run(size_t k) const { return *runs_.at(k); }
    /// The time every realization covers (the earliest end).
    double EndTime() const;
    /// Dissolved fraction at t: mean over the realizations, with its standard error.
    Estimate FractionAt(double t) const;
    /// First time the dissolved fraction reaches f, over the realizations.
    Estimate TimeToFraction(double f) const;
    /// Mean dissolution time of the first fraction f of the particles, over the realizations.
    Estimate MeanTimeOfFirst(double f) const;
    /// The noise floor of a single run: the mean over pairs of realizations of their largest
    /// dissolved-fraction difference (NaN with one realization).
    double RealizationSpread() const;
    /// `samples` rows (t, mean fraction, standard error) from 0 to EndTime().
    std::vector<std::vector<double>> FractionSeries(int samples) const;
    /// Every step time of every realization up to EndTime(), ascending: the mean fraction is a
    /// step function that changes only there.
    std::vector<double> StepTimes() const;

  private:
    /// A per-run statistic's mean and standard error over the realizations.
    template <typename Statistic>
    Estimate Over(Statistic statistic) const;

    std::vector<const DissolutionRun*> runs_;
};

/// Realizations 0 .. count-1 of a case, run (or recalled) by `runs`.
Ensemble SimulateEnsemble(ShapeRuns& runs, ShapeCase c, int count);

/// Eq. 7 samples (E0, S, T) for every shape at every activation energy, T the mean over
/// `realizations` runs of each (with its standard error) of the time to `fraction` dissolved;
/// the runs are made (or recalled) by `runs`.
std::vector<DissolutionSample> MeasureDissolutionTimes(ShapeRuns& runs,
                                                       const std::vector<RockShape>& shapes,
                                                       const std::vector<float>& activations,
                                                       int resolution, Backend backend,
                                                       int realizations, Stirring stirring,
                                                       double fraction = kDissolvedFraction);

/// The largest difference of two ensembles' mean dissolved fraction over the time both cover,
/// where it happens, and the standard error of the difference there (for one run each: the
/// runs' own largest difference, the paper's Sec. 4.2 metric).
struct EnsembleDifference {
    double value = 0.0;
    double time = 0.0;
    double standardError = 0.0;
};
EnsembleDifference MaxMeanFractionDifference(const Ensemble& a, const Ensemble& b);

}  // namespace strata

// What the dissolution checks (shapes, sampling, resolution, timestep, layers) share on top of
// the stirred tank and its ensembles (src/calibrate): their reference E0, their size from the
// scene registry, and the comparison of two ensembles as a verdict.
#pragma once

#include <string>

#include "src/calibrate/ensemble.h"
#include "src/validation/validation.h"

namespace strata {

/// E0 (m^2/s) of the single-case checks (sampling, resolution, time step), all three in the
/// current-and-slosh tank: one of the sweep's values.
constexpr float kReferenceActivation = 0.1f;

/// The scene's resolution: the option when given, else the scene's default from the registry.
int SceneResolution(const ValidationOptions& options, const std::string& scene);
/// Realizations per case: the option when given, else the scene's default from the registry.
int SceneRealizations(const ValidationOptions& options, const std::string& scene);

/// The stirred-tank runs of `options`: never null in a scene RunValidation runs.
ShapeRuns& ShapeRunsOf(const ValidationOptions& options);

/// Table rows for two ensembles of one rock: particles, spacings, T50 and T95 (mean +- se over
/// the realizations) and the first realization's run line.
std::string CompareEnsembles(const std::string& labelA, const Ensemble& a,
                             const std::string& labelB, const Ensemble& b);

/// Writes both ensembles' mean dissolved fraction against time as rows (case, t,
/// mean_fraction, standard_error), case 0 = a.
void WriteEnsemblePairCsv(const std::string& path, const Ensemble& a, const Ensemble& b);

/// The verdict of a two-case comparison by the largest difference of the mean dissolved
/// fraction (`sampling`, `resolution`); the table also gives each case's realization spread.
ValidationResult FractionDifferenceVerdict(const std::string& name, const std::string& header,
                                           const std::string& labelA, const Ensemble& a,
                                           const std::string& labelB, const Ensemble& b,
                                           double target, const ValidationOptions& options);

}  // namespace strata

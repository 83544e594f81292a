// The dissolution checks' registry look-ups and the two-ensemble verdict.
#include "src/validation/dissolution_checks.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "src/common/csv_file.h"
#include "src/common/error.h"

namespace strata {

namespace {
const ValidationScene& RegisteredScene(const std::string& scene) {
    if (const ValidationScene* s = FindValidationScene(scene)) return *s;
    throw Error("validate", "no scene " + scene);
}
}  // namespace

int SceneResolution(const ValidationOptions& options, const std::string& scene) {
    return options.resolution > 0 ? options.resolution : RegisteredScene(scene).defaultResolution;
}

int SceneRealizations(const ValidationOptions& options, const std::string& scene) {
    return options.realizations > 0 ? options.realizations
                                    : RegisteredScene(scene).defaultRealizations;
}

ShapeRuns& ShapeRunsOf(const ValidationOptions& options) {
    if (!options.shapeRuns)
        throw Error("validate", "a dissolution check was run without stirred-tank runs to use");
    return *options.shapeRuns;
}

std::string CompareEnsembles(const std::string& labelA, const Ensemble& a,
                             const std::string& labelB, const Ensemble& b) {
    std::ostringstream t;
    t.precision(4);
    t << "  case  realizations  particles  solute_spacing_m  fluid_spacing_m  T50_s  T95_s  "
         "realization_spread\n";
    for (const auto& [label, e] : {std::pair{&labelA, &a}, std::pair{&labelB, &b}})
        t << "  " << *label << "  " << e->size() << "  " << e->run(0).RockCount() << "  "
          << e->run(0).soluteSpacing << "  " << e->run(0).fluidSpacing << "  "
          << e->TimeToFraction(0.5).Format() << "  "
          << e->TimeToFraction(kDissolvedFraction).Format() << "  " << e->RealizationSpread()
          << "\n";
    t << "  " << labelA << ": " << a.run(0).Describe() << "\n";
    t << "  " << labelB << ": " << b.run(0).Describe() << "\n";
    t << "  (T +- standard error of the mean over the realizations; realization_spread = mean "
         "largest dissolved-fraction difference between two realizations of the same case)\n";
    return t.str();
}

void WriteEnsemblePairCsv(const std::string& path, const Ensemble& a, const Ensemble& b) {
    std::vector<std::vector<double>> rows;
    for (const Ensemble* e : {&a, &b})
        for (const std::vector<double>& row : e->FractionSeries(201))
            rows.push_back({e == &a ? 0.0 : 1.0, row[0], row[1], row[2]});
    WriteCsv(path, "case,t,mean_dissolved_fraction,standard_error", rows);
}

ValidationResult FractionDifferenceVerdict(const std::string& name, const std::string& header,
                                           const std::string& labelA, const Ensemble& a,
                                           const std::string& labelB, const Ensemble& b,
                                           double target, const ValidationOptions& options) {
    const EnsembleDifference diff = MaxMeanFractionDifference(a, b);
    ValidationResult r;
    r.name = name;
    std::ostringstream t;
    t << header << ", device " << DeviceDescription(options.backend) << "\n";
    t << CompareEnsembles(labelA, a, labelB, b);
    t << "  max |mean dissolved fraction difference| over the run = " << diff.value;
    if (std::isfinite(diff.standardError)) t << " +- " << diff.standardError;
    t << " (at t = " << diff.time << " s)\n";
    r.table = t.str();
    r.metric = "max_fraction_difference";
    r.value = diff.value;
    r.figures = {{"standard_error", diff.standardError}};
    std::ostringstream tg;
    tg << "<=" << target;
    r.target = tg.str();
    r.pass = diff.value <= target;
    if (!options.csvPath.empty()) WriteEnsemblePairCsv(options.csvPath, a, b);
    return r;
}
}  // namespace strata

// The validation registry, verdict lines and CSV output.
#include "src/validation/validation.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cuda/simulation.h"
#include "src/calibrate/stirred_tank.h"
#include "src/common/error.h"
#include "src/validation/hard_cases.h"

namespace strata {

std::string ValidationResult::Verdict() const {
    std::ostringstream s;
    s << (pass ? "PASS " : "FAIL ") << name << ": " << metric << "=" << value
      << " target=" << target;
    return s.str();
}

double ValidationResult::Figure(const std::string& figure) const {
    for (const auto& [n, v] : figures)
        if (n == figure) return v;
    return std::nan("");
}

namespace {
// Realizations per case of the two-case dissolution checks: their stirred tank is chaotic (two
// realizations' dissolved-fraction curves differ by 5-7 % at L/d = 8), so each case is an
// ensemble; the standard error of `sampling`'s difference of means was 1.4 % with 8
// realizations and 2.3 % with 4 (the test suite's).
constexpr int kDissolutionRealizations = 8;
constexpr int kDissolutionCiRealizations = 4;
// `resolution` at its default L/d = 16 against 8: one realization of the finer case takes ~4
// minutes on 2 cores, so two.
constexpr int kResolutionRealizations = 2;
// The 12-case sweep of `shapes` and `calibrate`: 3 realizations (about 6 minutes on 2 cores); the
// test suite runs one, its regression guard.
constexpr int kSweepRealizations = 3;

/// A hard case's row: `measure` runs it, its checks the verdict (HardCaseReport::ToResult).
ValidationScene HardCase(const char* name, const char* description, int defaultResolution,
                         int ciResolution, HardCaseMeasure* measure) {
    return {name, description, defaultResolution, ciResolution, nullptr, false, 1, 1, measure};
}
}  // namespace

const std::vector<ValidationScene>& ValidationScenes() {
    static const std::vector<ValidationScene> scenes = {
        {"hydrostatic", "water at rest in a tank: density error and pressure against rho g d", 20,
         16, &RunHydrostatic, true},
        {"dam-break", "collapsing water column (L wide, 2L high) against Martin & Moyce 1952", 40,
         20, &RunDamBreak, true},
        {"shapes", "sphere, cube and spiky cube of equal volume in stirred water: T(E0) vs Eq. 7",
         8, 8, &RunShapes, false, kSweepRealizations, 1},
        {"calibrate",
         "the shapes sweep fitted (recession law, Eq. 7) predicts a held-out plate's time", 8, 8,
         &RunCalibrate, false, kSweepRealizations, 1},
        {"sampling", "solute sampled 2x finer, fluid unchanged: dissolved fraction difference", 8,
         8, &RunSampling, false, kDissolutionRealizations, kDissolutionCiRealizations},
        {"resolution", "fluid and solute both 2x coarser: dissolved fraction difference", 16, 8,
         &RunResolution, false, kResolutionRealizations, kDissolutionCiRealizations},
        {"timestep", "time step halved: change of the dissolution time", 8, 8, &RunTimestep, false,
         kDissolutionRealizations, kDissolutionCiRealizations},
        {"layers", "three-layer block under a current: the weak middle layer recedes fastest", 8, 6,
         &RunLayers},
        HardCase("hard-waves",
                 "violent waves (3x coastal-arch, 1 s period) against a vertical cliff", 12, 8,
                 &MeasureHardWaves),
        HardCase("hard-impact",
                 "water block falling 4 m onto rock at 8.9 m/s: survives, no energy created", 20,
                 10, &MeasureHardImpact),
        HardCase("hard-strata",
                 "a bed thinner than the spacing, a bed of E0 = 0 and one of E0 = infinity", 20, 12,
                 &MeasureHardStrata),
        HardCase("hard-utm",
                 "one headland at the origin and at 500 km E, 5000 km N: identical results", 8, 5,
                 &MeasureHardUtm),
        HardCase("hard-terrain",
                 "nodata holes, a 20 m spike, a 5 m pit, flat ground; impossible ones refused", 12,
                 8, &MeasureHardTerrain),
        HardCase("hard-long-run",
                 "tiny tank at rest for 100k steps: density error bounded, no energy growth", 6, 6,
                 &MeasureHardLongRun),
        HardCase("hard-cfl-edge",
                 "coarse dam break at CFL 0.8-1.0: stable or a clear error, never garbage", 10, 6,
                 &MeasureHardCflEdge),
        {"rigid-fall",
         "a tumbling rock block dropped 2 m onto the floor comes to rest (rigid body, no water)",
         12, 6, &RunRigidFall},
        {"buoyancy",
         "a raft of density 500 floats at its Archimedes draft, a 2500 cube sinks (body + water)",
         12, 8, &RunBuoyancy},
        {"spinning",
         "a rock bar spinning in still water (paper model): leading faces dissolve first", 16, 16,
         &RunSpinning},
    };
    return scenes;
}

namespace {
/// Runs scene `s` with `o`, on stirred-tank runs of its own unless `o` brings some.
ValidationResult RunScene(const ValidationScene& s, ValidationOptions o) {
    ShapeRuns own;
    if (!o.shapeRuns) o.shapeRuns = &own;
    return s.measure ? s.measure(o).ToResult(o) : s.run(o);
}
}  // namespace

const ValidationScene* FindValidationScene(const std::string& name) {
    for (const ValidationScene& s : ValidationScenes())
        if (name == s.name) return &s;
    return nullptr;
}

ValidationResult RunValidation(const std::string& name, const ValidationOptions& options) {
    const ValidationScene* s = FindValidationScene(name);
    if (!s) {
        std::string names;
        for (const ValidationScene& known : ValidationScenes())
            names += std::string(names.empty() ? "" : ", ") + known.name;
        throw UsageError("validate", "unknown validation '" + name + "' (known: " + names + ")");
    }
    ValidationOptions o = options;
    if (o.resolution <= 0) o.resolution = s->defaultResolution;
    if (o.realizations <= 0) o.realizations = s->defaultRealizations;
    if (o.soluteRefinement != 1 && name != "sampling")
        throw UsageError("--solute-refinement", "only the 'sampling' validation has it");
    if (o.solver != PressureSolver::Wcsph && !s->solverChoice)
        throw UsageError("--solver", "validation '" + name +
                                         "' runs WCSPH only (its tank is calibrated for it)");
    return RunScene(*s, o);
}

ValidationResult RunValidationAtCiSize(const std::string& name, ShapeRuns* shapeRuns) {
    const ValidationScene* s = FindValidationScene(name);
    if (!s) return RunValidation(name, {});  // throws the unknown-name UsageError
    ValidationOptions o;
    o.resolution = s->ciResolution;
    o.realizations = s->ciRealizations;
    o.shapeRuns = shapeRuns;
    return RunScene(*s, o);
}

std::string SolverIterations(const TimeStepStats& s) {
    if (s.densityIterations == 0 || s.steps == 0) return "";
    std::ostringstream o;
    o.precision(3);
    o << " (" << double(s.densityIterations) / double(s.steps) << " density / "
      << double(s.divergenceIterations) / double(s.steps)
      << " divergence iterations per step, at most " << s.maxDensityIterations << ", "
      << s.unconvergedSolves << " unconverged)";
    return o.str();
}

}  // namespace strata

// Validation scenes: physics checks shared by `strata validate NAME` and the test suite.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "cuda/platform.h"
#include "cuda/sph_params.h"

namespace strata {

class ShapeRuns;

struct ValidationOptions {
    Backend backend = Backend::Cpu;
    /// Resolution: particles across the scene's reference length (0 = the scene's default).
    int resolution = 0;
    std::string csvPath;  ///< where to write the simulated series ("" = none)
    float cfl = 0.0f;     ///< CFL number of the adaptive time step (0 = the scene's default)
    PressureSolver solver = PressureSolver::Wcsph;
    bool quiet = false;
    /// Realizations per case of the dissolution checks (0 = the scene's default).
    int realizations = 0;
    /// `sampling` only: compares solute spacings d/N and d/(2N) (N = 1: d and d/2).
    int soluteRefinement = 1;
    /// The stirred-tank runs the dissolution checks make and recall, owned by the caller that
    /// shares them between scenes (the dissolution test binary); null: RunValidation gives the
    /// scene runs of its own.
    ShapeRuns* shapeRuns = nullptr;
};

struct ValidationResult {
    std::string name;
    bool pass = false;
    std::string metric;  ///< e.g. "max_rel_error"
    double value = 0.0;
    std::string target;  ///< e.g. "<= 0.10"
    std::string table;   ///< the comparison table, printed before the verdict
    /// Named figures besides the metric (e.g. hydrostatic's density_error), for tests.
    std::vector<std::pair<std::string, double>> figures;
    double Figure(const std::string& name) const;  ///< NaN when absent
    std::string Verdict() const;                   ///< "PASS|FAIL NAME: metric=value target=..."
};

struct HardCaseReport;
/// A validation scene's run: the verdict, its table and figures.
using ValidationRun = ValidationResult(const ValidationOptions& options);
/// A hard case's run: its checks one by one (src/validation/hard_cases.h), which tests read;
/// HardCaseReport::ToResult makes them the scene's verdict.
using HardCaseMeasure = HardCaseReport(const ValidationOptions& options);

struct ValidationScene {
    const char* name;
    const char* description;
    int defaultResolution;      ///< finishes within a few minutes on a 2-core machine
    int ciResolution;           ///< the size the test suite runs
    ValidationRun* run;         ///< null for a hard case, which `measure` runs
    bool solverChoice = false;  ///< honours ValidationOptions::solver (else WCSPH only)
    /// Realizations per case (dissolution checks compare ensemble means; 1 elsewhere).
    int defaultRealizations = 1;
    int ciRealizations = 1;
    HardCaseMeasure* measure = nullptr;  ///< a hard case's measurement, else null
};

/// Every validation scene, in a fixed order.
const std::vector<ValidationScene>& ValidationScenes();
/// The scene named `name`, or null.
const ValidationScene* FindValidationScene(const std::string& name);
/// Runs the named scene; throws strata::UsageError for an unknown name (listing valid ones).
ValidationResult RunValidation(const std::string& name, const ValidationOptions& options);
/// Runs the named scene on the CPU at its CI resolution (what the test suite checks), with the
/// stirred-tank runs of `shapeRuns` when given.
ValidationResult RunValidationAtCiSize(const std::string& name, ShapeRuns* shapeRuns = nullptr);

ValidationRun RunHydrostatic;
ValidationRun RunDamBreak;
/// Paper Fig. 4: sphere, cube and spiky cube in stirred water, T(E0, S) against Eq. 7.
ValidationRun RunShapes;
/// Eq. 7 fitted on the Fig. 4 shapes, inverted for a target time on a held-out thin plate.
ValidationRun RunCalibrate;
/// Sec. 4.2: the solute sampled at two spacings 2x apart, the fluid unchanged.
ValidationRun RunSampling;
/// Fluid and solute both 2x coarser (a preview): the dissolved fraction compared.
ValidationRun RunResolution;
/// The time step halved: the dissolution time compared.
ValidationRun RunTimestep;
/// A three-layer block under a current: the weak middle layer recedes fastest.
ValidationRun RunLayers;
/// A tumbling block released in air lands on the floor and comes to rest (src/rigid): kinetic
/// energy below 1e-3 of the fall's, penetration never deeper than d / 2. Resolution: particles
/// along it.
ValidationRun RunRigidFall;
/// Two-way coupled bodies in still water (FluidCoupling): a raft of density 500 released a
/// spacing off its waterline settles at the Archimedes draft (within 5 %, averaged over the
/// last second, and stays within it), a cube of 2500 sinks to the floor and stays. Resolution:
/// particles across the 0.5 m depth.
ValidationRun RunBuoyancy;
/// Paper Sec. 3.2 / Fig. 3: a rock bar held spinning in still water under the `paper` model
/// dissolves from its leading faces first (the water measured against the rock's omega x r).
/// Resolution: particles across the 0.5 m tank.
ValidationRun RunSpinning;

struct TimeStepStats;
/// " (N density / M divergence iterations per step, K unconverged)" for DFSPH runs, "" else.
std::string SolverIterations(const TimeStepStats& stats);

}  // namespace strata

// The hard cases (issue 6): scenes at the edge of what the solver handles, and the shared
// bookkeeping that says whether a run stayed physical: density error, speed, energy, non-finite
// values, particle counts, and any strata::Error the solver stopped with.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cuda/simulation.h"
#include "src/scene/scene_config.h"
#include "src/strata/strata_model.h"
#include "src/terrain/heightfield.h"
#include "src/validation/validation.h"

namespace strata {

struct SceneEstimate;

/// What one snapshot says about the fluid.
struct FluidStats {
    size_t fluid = 0;      ///< fluid particles
    size_t dissolved = 0;  ///< particles of kind Dissolved
    size_t nonFinite = 0;  ///< particles with a NaN/inf position, velocity or fluid density
    size_t outside = 0;    ///< fluid particles outside the domain box (half a spacing slack)
    /// Largest compression max((rho - rho0) / rho0) over the fluid. This is the WCSPH density
    /// error: a deficit is not one, because the summation density of a particle at the free
    /// surface or in a spray is truncated by the missing neighbours (alone it reads rho0 / pi).
    double compression = 0.0;
    double deficit = 0.0;  ///< largest (rho0 - rho) / rho0: free surface and spray, reported only
    double meanCompression = 0.0;  ///< mean of max(rho - rho0, 0) / rho0 over the fluid
    double maxSpeed = 0.0;
    double kinetic = 0.0;    ///< J
    double potential = 0.0;  ///< J, m |g| (z - zRef)
    /// J: the Tait equation of state's stored (internal) energy, sum m e(rho) with
    /// e = int_rho0^rho p / rho'^2 drho' (see TaitElasticEnergy). The pressure force of WCSPH is
    /// the gradient of this energy, so a compressed start (CompressToHydrostaticRest) holds
    /// energy that the flow may turn into motion without any being created.
    double elastic = 0.0;
    /// Every fluid particle has a density: false in a snapshot taken before the first step,
    /// whose densities the engine has not computed yet (elastic reads 0 there).
    bool densityKnown = true;
    /// Kinetic + potential + elastic: what a closed, viscous flow can only lose.
    double Total() const { return kinetic + potential + elastic; }
};

/// Specific elastic energy e(rho) = int_rho0^rho p(rho') / rho'^2 drho' (J/kg) of the Tait
/// pressure p = max(0, B ((rho/rho0)^gamma - 1) + p_b). With r = rho / rho0 and p_b = 0 it is
/// (B / rho0) [r^(gamma-1) / (gamma-1) + 1/r - gamma / (gamma-1)] above rho0 and 0 below it
/// (the clamp leaves no pressure to do work there).
double TaitElasticEnergy(const SphParams& sph, double rho);

/// Statistics of a snapshot (creation order or not) under `sph`; potential energy above zRef.
FluidStats MeasureFluid(const HostParticles& snap, const SphParams& sph, float zRef);

/// When a monitored run takes snapshots, and what it does with them.
struct MonitorOptions {
    double sampleInterval = 0.05;  ///< s of simulated time between snapshots (0 = by steps)
    long sampleSteps = 0;          ///< or every this many steps (0 = by time)
    long maxSteps = 0;             ///< stop after this many steps (0 = run to the end time)
    float zRef = 0.0f;             ///< potential energy reference height (m)
    /// Called with every snapshot (also the initial one and the last one).
    std::function<void(const Simulation&, const HostParticles&, const FluidStats&)> onSample;
};

/// What the solver did in one run, and the worst of what its snapshots showed.
struct RunRecord {
    std::string label;
    size_t fluid = 0, solid = 0;  ///< at the start
    long steps = 0;
    double time = 0.0;
    float dtMin = 0.0f, dtMax = 0.0f;
    float maxSpeed = 0.0f;  ///< largest |v| of any step (the time step's probe, not a sample)
    int samples = 0;
    double worstCompression = 0.0, worstDeficit = 0.0;
    double worstMeanCompression = 0.0;  ///< worst snapshot's mean compression
    double worstCompressionTime = 0.0;  ///< s, when the worst compression was sampled
    size_t nonFinite = 0;               ///< worst snapshot
    size_t outside = 0;                 ///< worst snapshot
    long fluidChange = 0;               ///< largest |fluid count - initial| over the snapshots
    long particleChange = 0;            ///< largest |all particles - initial|
    /// FluidStats::Total (J): kinetic + potential + elastic. The start is the first snapshot
    /// with densities (after step 1: the first one's are not computed yet).
    double energyStart = 0.0, energyEnd = 0.0, energyMax = 0.0;
    double potentialStart = 0.0;
    size_t dissolvedEnd = 0;
    bool threw = false;  ///< the solver stopped with a strata::Error
    std::string error;   ///< its message
    HostParticles last;  ///< the last snapshot (creation order)

    /// Largest growth of the total (kinetic + potential + elastic) energy over the start, as a
    /// fraction of the starting potential energy (the energy scale of a fluid at rest above
    /// zRef).
    double EnergyGrowth() const;
    /// Finished, finite, nothing lost, nothing outside the domain.
    bool Clean() const {
        return !threw && nonFinite == 0 && fluidChange == 0 && particleChange == 0 && outside == 0;
    }
    /// One table row (see RunTableHeader).
    std::string Row() const;
};

std::string RunTableHeader();

/// Builds the simulation and advances it to `endTime` (or `maxSteps`), taking snapshots; a
/// strata::Error from the constructor or a step is recorded, not thrown.
RunRecord RunMonitored(const std::string& label, const SimulationConfig& config,
                       const HostParticles& particles, double endTime,
                       const MonitorOptions& monitor);

/// One physical requirement of a hard case, measured.
struct HardCheck {
    std::string what;
    double value = 0.0;
    std::string target;
    bool pass = false;
};

/// A hard case's table, runs and checks; becomes the ValidationResult (all checks must pass).
struct HardCaseReport {
    std::string name;
    std::string header;  ///< first table lines: the scene
    std::vector<RunRecord> runs;
    std::vector<HardCheck> checks;
    std::string notes;  ///< lines after the checks

    void Check(const std::string& what, double value, const std::string& target, bool pass) {
        checks.push_back({what, value, target, pass});
    }
    /// The check every hard run must pass: finished, finite, nothing lost (RunRecord::Clean).
    void CheckClean(const RunRecord& run, const std::string& what = "finished clean") {
        Check(what, run.Clean(), "1 (no error, no NaN, nothing lost)", run.Clean());
    }
    /// Table: header, runs, checks (each marked ok/FAIL), notes. The verdict's metric is the
    /// first check's; the target adds how many checks passed. Writes the runs to csvPath.
    ValidationResult ToResult(const ValidationOptions& options) const;
};

/// The hard cases' water: its kinematic viscosity nu and the box walls' no-slip nu_b (m^2/s),
/// fixed in physical units so a case means the same at every resolution. 0.02 m^2/s is the
/// presets' value when the cases were adapted to the laminar viscosity: Re = sqrt(g L) L / nu
/// = 55 for the 0.5 m dam break, whose wall layer L / sqrt(Re) = 7 cm is about a spacing at
/// L/d = 6-10. Inviscid water on frictionless walls (nu = nu_b = 0, alpha = 0.02) gains
/// energy in the core: 11 % of E_pot in hard-cfl-edge at CFL 0.4, 2.9 x in hard-long-run
/// (measured at CI size).
constexpr float kHardCaseViscosity = 0.02f;

/// The water and dissolution settings of the hard cases built through BuildScene, set here
/// rather than taken from SceneConfig's defaults (which follow the presets): nu = nu_b =
/// kHardCaseViscosity (the scene builder gives the walls the water's viscosity), Monaghan
/// alpha = 0.01, the `surface` model at Z = 0.1 m/s.
void SetHardCaseSimSettings(SimSettings& sim);

/// An in-memory heightfield of width x height cells of `cell` metres, z(x, y) in the local
/// frame (x = col * cell, y = (height - 1 - row) * cell), every cell valid, no georeferencing.
Heightfield MakeHeightfield(int width, int height, double cell,
                            const std::function<double(double, double)>& z);

/// Joukowsky's water hammer through Tait: an impact at speed v on a rigid wall raises the
/// pressure by rho0 c0 v, a compression of (1 + gamma v / c0)^(1/gamma) - 1 (7.9 % at v = c0 /
/// 10). No particle of a stable run is compressed beyond the hammer of its fastest flow.
double WaterHammerCompression(const SphParams& sph, double speed);

/// "F fluid + S erodible rock + H rock shell + B wall particles": a built scene's counts, as
/// the headers of the hard cases built through BuildScene give them.
std::string DescribeParticleCounts(const SceneEstimate& counts);

/// Dissolved rock volume per layer (m^3): dissolved particles times the rock voxel volume.
std::vector<double> DissolvedPerLayer(const HostParticles& snap, int layers, double voxelVolume);

/// The hard cases, each measured (tests read the checks) and as a validation scene.
HardCaseMeasure MeasureHardWaves, MeasureHardImpact, MeasureHardStrata, MeasureHardUtm,
    MeasureHardTerrain, MeasureHardLongRun, MeasureHardCflEdge;

/// Measures the named hard case on the CPU at its CI resolution (ValidationScenes()), as the
/// test suite does; throws strata::UsageError for a name that is not a hard case.
HardCaseReport MeasureHardCaseAtCiSize(const std::string& name);

}  // namespace strata

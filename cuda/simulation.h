// Simulation: owns a backend engine and advances the particle system with adaptive steps.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "engine.h"

namespace strata {

struct SimulationConfig {
    SphParams sph;
    DissolutionParams dissolution;
    DrivingForces forces;
    /// forces.openRiver's corridor per column (row-major, columnsX x columnsY): 0 outside, 1
    /// inside, 2 + k in inflow k's buffer
    std::vector<uint8_t> riverColumns;
    std::vector<Vec4> riverInflowVelocity;  ///< per inflow k: its velocity (m/s; w unused)
    Backend backend = Backend::Cpu;
    size_t memoryLimitBytes = 0;  ///< 0: the backend's free memory
    /// Rigid bodies may attach during the run (their arrays are then in the memory check).
    bool rigidBodies = false;
};

/// Running record of the adaptive time step.
struct TimeStepStats {
    long steps = 0;
    double time = 0.0;
    float dtMin = 0.0f, dtMax = 0.0f, lastDt = 0.0f;
    float maxSpeed = 0.0f;  ///< largest |v| seen
    // DFSPH's solves (all 0 for WCSPH): iterations summed over the run, the most in one step,
    // and the solves that stopped at the iteration limit before reaching their tolerance.
    long densityIterations = 0, divergenceIterations = 0;
    int maxDensityIterations = 0;
    long unconvergedSolves = 0;
    /// Particle-steps in which water would have left the domain and was held on its face.
    long clampedAtDomain = 0;
};

/// A simulation between two steps, for checkpoints (src/checkpoint): everything a later step
/// reads. The scene it belongs to (config, initial particles) is not part of it.
struct SimulationState {
    TimeStepStats stats;
    bool solidChanged = true;
    bool rockDissolvedSinceLabel = true;
    EngineState engine;
};

class Simulation {
  public:
    /// Validates the scene (counts, memory, grid size) before allocating anything.
    Simulation(const SimulationConfig& config, const HostParticles& particles);

    /// One adaptive step, never past `timeLimit`. Throws strata::Error on NaN/Inf, runaway
    /// velocities or a collapsing time step, naming the step and the particle counts.
    void Step(double timeLimit = 1e30);
    /// Steps until `time`; `onStep` (may be empty) is called after each step and may return
    /// false to stop early.
    void AdvanceTo(double time, const std::function<bool(const Simulation&)>& onStep = {});

    /// The state between steps. Throws strata::Error once bodies are attached (not saved yet);
    /// rock labels are not saved: a restored run labels the rock afresh.
    SimulationState SaveState() const;
    /// Continues from `state`, saved by a Simulation built from the same config and particles
    /// (call before the first step): later steps give the bits the saved run would have.
    void RestoreState(const SimulationState& state);

    const TimeStepStats& stats() const { return stats_; }
    double time() const { return stats_.time; }
    /// All particles in creation order (dissolved ones carry their dissolution time).
    HostParticles Snapshot() const;
    /// By creation id: 1 where the rock is still there (solute, not dissolved). Cheaper than
    /// Snapshot by the state's size: one byte per particle leaves the device.
    std::vector<uint8_t> RockLeftById() const { return engine_->RockLeftById(); }
    /// The creation ids, ascending, of the rock there at the last RockLeftById or RockGoneById
    /// and dissolved since: as large as what dissolved. Empty before the first RockLeftById.
    std::vector<uint32_t> RockGoneById() const { return engine_->RockGoneById(); }
    /// The positions (w: kind) of the particles of these creation ids, in their order.
    std::vector<Vec4> PositionsById(const std::vector<uint32_t>& ids) const {
        return engine_->PositionsById(ids);
    }
    int ActiveCount() const { return engine_->ActiveCount(); }
    /// Rock volume still solid (m^3): under the `surface` model the undissolved fractions
    /// count, so this falls continuously.
    double SoluteVolume() const { return engine_->SoluteVolume(); }
    std::vector<int> NeighbourCounts() { return engine_->NeighbourCounts(); }
    /// Labels the connected components of the rock as it is now (cuda/rock_components.h) and
    /// returns their counts (one read of two integers). Rock is bonded to its face neighbours
    /// (FaceConnectedRock) as it lies at the first call; pieces joined to neither the fixed rock
    /// nor the walls are bodies. Throws strata::Error when the rock lattice is too coarse for the
    /// neighbour grid (rock spacing above 1.67 x the fluid spacing) or the rock is no lattice.
    RockComponentCounts LabelRock();
    /// The last LabelRock's labels by creation id and its bodies; empty before the first.
    RockComponents RockLabels();
    /// True when rock dissolved since the last LabelRock (and before the first): only then can
    /// a piece have come loose, so the step loop labels only then.
    bool RockDissolvedSinceLabel() const { return rockDissolvedSinceLabel_; }
    /// The last LabelRock's body particles only (ascending creation ids with their labels):
    /// as large as the bodies, not the scene. Empty before the first labelling.
    RockBodyMembers RockBodyMembersById() { return engine_->RockBodyMembersById(); }
    /// Rigid bodies moving in the water (issue 16; cuda/body_coupling.h): the particles of
    /// creation ids `ids` form new bodies, ids[k] in body body[k] (bodyCount() .. bodies - 1) at
    /// offset offsets[k] in its frame; the bodies attached before keep theirs. Body particles
    /// must be solid. Each step then also computes the fluid's force on every body, read with
    /// BodyLoads. Call again for the bodies that come later (rock cut loose during a run); the
    /// cost is that of `ids`, not of the scene. Throws strata::Error for no new body, for
    /// DFSPH (its solves' pressure impulses are not yet returned to the bodies) and for
    /// malformed input. Scenes that never call this run no body pass and hold no body array.
    void AttachBodies(const std::vector<uint32_t>& ids, const std::vector<int32_t>& body,
                      const std::vector<Vec4>& offsets, int bodies);
    /// A reshaped body's particles (RigidWorld::Reshape): the particles of creation ids `ids`
    /// get the body body[k] (-1: no body any more, a dissolved one) and offset offsets[k]; call
    /// SetBodyPoses after. Throws strata::Error before AttachBodies or for ids or bodies out of
    /// range.
    void UpdateBodyParticles(const std::vector<uint32_t>& ids, const std::vector<int32_t>& body,
                             const std::vector<Vec4>& offsets) {
        engine_->UpdateBodyParticles(ids, body, offsets);
    }
    /// Places each body's particles at its pose and moves them with its velocity (one pose per
    /// body, in body order); call before the step that should see them there.
    void SetBodyPoses(const std::vector<BodyPose>& poses);
    /// The fluid's force and torque (about each pose's centre) on every body in the last step.
    std::vector<BodyLoad> BodyLoads() { return engine_->BodyLoads(); }
    int bodyCount() const { return bodyCount_; }
    const SimulationConfig& config() const { return config_; }
    const GridSpec& grid() const { return grid_; }
    size_t fluidCount() const { return fluidCount_; }
    size_t solidCount() const { return solidCount_; }
    /// Every particle the scene handed in, whatever its kind (a river's reserve too): creation
    /// ids run 0 .. totalCount() - 1.
    size_t totalCount() const { return totalCount_; }

  private:
    std::string Where() const;

    SimulationConfig config_;
    GridSpec grid_{};
    std::unique_ptr<StepEngine> engine_;
    TimeStepStats stats_;
    bool solidChanged_ = true;
    bool rockDissolvedSinceLabel_ = true;
    RockComponentCounts lastLabel_;
    size_t totalCount_ = 0;
    size_t fluidCount_ = 0, solidCount_ = 0;
    int bodyCount_ = 0;
};

/// The uniform grid a scene needs: covers every particle and the fluid domain; periodic axes
/// span exactly the domain's period.
GridSpec MakeGrid(const SphParams& sph, const HostParticles& particles);

/// "wcsph" or "dfsph"; anything else throws strata::UsageError naming `key`.
PressureSolver ParsePressureSolver(const std::string& name, const std::string& key);
const char* PressureSolverName(PressureSolver solver);
/// "surface" or "paper"; anything else throws strata::UsageError naming `key`.
DissolutionModel ParseDissolutionModel(const std::string& name, const std::string& key);
const char* DissolutionModelName(DissolutionModel model);

/// Free memory on the backend (bytes).
size_t AvailableMemory(Backend backend);

}  // namespace strata

// StepEngine: the backend-specific owner of the particle buffers that runs one step.
#pragma once

#include <memory>

#include "body_coupling.h"
#include "dissolution_params.h"
#include "neighbour_grid.h"
#include "particles.h"
#include "rock_components.h"
#include "sph_params.h"

namespace strata {

/// What one step reports back to the host (a handful of scalars, read once per step).
struct StepProbe {
    float maxSpeed2 = 0.0f;
    float maxAccel2 = 0.0f;  ///< DFSPH: of the non-pressure acceleration
    int activeCount = 0;
    int divergenceIterations = 0;  ///< DFSPH's divergence solve (0 for WCSPH)
    bool divergenceConverged = true;
};

/// What the second half of a step reports.
struct StepOutcome {
    bool dissolvedAny = false;
    int densityIterations = 0;  ///< DFSPH's density solve (0 for WCSPH)
    int clampedAtDomain = 0;    ///< fluid particles kept from leaving the domain this step
    bool densityConverged = true;
};

/// The fluid's force on one body (N) and its torque about the body's centre (N m), world frame:
/// the ordered sum of BodyFluidForceAt over its particles.
struct BodyLoad {
    double force[3] = {0.0, 0.0, 0.0};
    double torque[3] = {0.0, 0.0, 0.0};
};

/// Everything of an engine that later steps read, for checkpoints (src/checkpoint). The particle
/// arrays are in the engine's own order, the cell order of the last sort: the next step's stable
/// sort starts from it and every neighbour sum follows it, so a run restored in another order
/// would part from the uninterrupted one in the last bits. The accelerations, the DFSPH factors
/// and the cell ranges are recomputed by every PrepareStep and are not part of it.
struct EngineState {
    std::vector<Vec4> pos, vel;
    std::vector<Vec2> rhoP, solidField;
    std::vector<Vec2> kSum;  ///< DFSPH only (empty for WCSPH): the warm start of its solves
    std::vector<float> energy, activation, dissolvedAt;
    std::vector<int32_t> layer;
    std::vector<uint32_t> id;
    float lastDt = 0.0f;  ///< DFSPH: the step its next divergence solve corrects after
};

/// Backend-neutral interface; EngineImpl<Exec> implements it for the CPU and for CUDA.
class StepEngine {
  public:
    virtual ~StepEngine() = default;
    /// Sorts particles by cell, rebuilds cell ranges, (re)computes solid volumes when the solid
    /// changed, then density and acceleration (DFSPH: density, the solve factors, the divergence
    /// solve on the velocities the last step left, then the non-pressure acceleration).
    /// Returns the maxima that fix the next dt.
    virtual StepProbe PrepareStep(float time, bool solidChanged) = 0;
    /// Dissolution (when enabled) at the current state, then integration by dt (DFSPH: the
    /// kick, the density solve, the drift).
    virtual StepOutcome FinishStep(float dt, float time) = 0;
    virtual HostParticles Download() const = 0;
    /// The state between two steps (EngineState). Throws strata::Error once rock was labelled
    /// or bodies attached: their bonds and poses are not part of it.
    virtual EngineState SaveState() const = 0;
    /// Replaces the state of a fresh engine of the same scene with `state` (same particle count,
    /// same solver); the next PrepareStep continues as the saved engine would have.
    virtual void RestoreState(const EngineState& state) = 0;
    virtual int ActiveCount() const = 0;
    /// Rock volume still solid (m^3), an ordered sum: see SoluteVolumeAt.
    virtual double SoluteVolume() = 0;
    /// Neighbours within h of each particle, indexed by creation id (-1 for dissolved ones).
    virtual std::vector<int> NeighbourCounts() = 0;
    /// Labels the rock's connected components (rock_components.h). The first call finds the
    /// bonds on the neighbour grid as the rock lies then (a fresh engine sorts first); later
    /// calls need no neighbour search and no sort.
    virtual RockComponentCounts LabelRockComponents(const ComponentParams& params) = 0;
    /// The last labelling's labels by creation id; empty before the first.
    virtual std::vector<uint32_t> RockLabelsById() = 0;
    /// The last labelling's body particles only (label below kTerrainLabel), ascending by id:
    /// what leaves the device is as large as the bodies, not as the scene.
    virtual RockBodyMembers RockBodyMembersById() = 0;
    /// Makes the particles of creation ids `ids` rigid bodies' particles: ids[k] joins body
    /// body[k] at offset offsets[k] in its frame; `bodies` bodies in all from then on. Particles
    /// attached before keep their bodies. From the first call PrepareStep also computes the
    /// fluid's force on each body particle; until then no body array exists and no body pass
    /// runs. The host work and the transfers are as large as `ids`, not as the scene.
    virtual void AttachBodies(const std::vector<uint32_t>& ids, const std::vector<int32_t>& body,
                              const std::vector<Vec4>& offsets, int bodies) = 0;
    /// 1 where the particle of creation id `id` is rock still there (solute, not dissolved), 0
    /// elsewhere: one byte per particle leaves the device, not the whole state (Download).
    virtual std::vector<uint8_t> RockLeftById() = 0;
    /// The creation ids, ascending, of the rock that was there at the last RockLeftById or
    /// RockGoneById and is not now (dissolved since): only those leave the device. Empty before
    /// the first RockLeftById.
    virtual std::vector<uint32_t> RockGoneById() = 0;
    /// The positions (w: kind) of the particles of these creation ids, in their order. Throws
    /// strata::Error for an id out of range.
    virtual std::vector<Vec4> PositionsById(const std::vector<uint32_t>& ids) = 0;
    /// Gives the particles of creation ids `ids` (attached already) the body body[k] (-1: none
    /// any more) and the body-frame offset offsets[k]: a body reshaped as its rock dissolves.
    virtual void UpdateBodyParticles(const std::vector<uint32_t>& ids,
                                     const std::vector<int32_t>& body,
                                     const std::vector<Vec4>& offsets) = 0;
    /// Moves every body particle to its body's pose (one per body) with its body's velocity.
    virtual void SetBodyPoses(const std::vector<BodyPose>& poses) = 0;
    /// The fluid's force and torque on each body from the last PrepareStep, summed on the host
    /// in particle order (deterministic); the torque is about the centre of the last poses.
    virtual std::vector<BodyLoad> BodyLoads() = 0;
};

struct EngineConfig {
    PressureSolver solver = PressureSolver::Wcsph;
    DfsphTolerances dfsph;
    StepConstants constants;
    GridSpec grid;
    DissolutionParams dissolution;
    std::vector<uint8_t> riverColumns;      ///< SimulationConfig::riverColumns
    std::vector<Vec4> riverInflowVelocity;  ///< SimulationConfig::riverInflowVelocity
};

std::unique_ptr<StepEngine> MakeCpuEngine(const EngineConfig& config, const HostParticles& init);
/// Throws strata::Error when the CUDA backend was not built.
std::unique_ptr<StepEngine> MakeCudaEngine(const EngineConfig& config, const HostParticles& init);

/// Bytes the engine allocates for n particles on a grid of `cells` cells (with `faceFilter`, the
/// per-cell water sums of a face filter wider than the kernel; with `rigidBodies`, the arrays
/// made when the first body attaches).
size_t EngineBytes(size_t particles, size_t cells, PressureSolver solver, bool faceFilter,
                   bool rigidBodies);

}  // namespace strata

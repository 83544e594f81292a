// StepEngine: the backend-specific owner of the particle buffers that runs one step.
#pragma once

#include <memory>

#include "dissolution_params.h"
#include "neighbour_grid.h"
#include "particles.h"
#include "sph_params.h"

namespace strata {

/// What one step reports back to the host (a handful of scalars, read once per step).
struct StepProbe {
    float maxSpeed2 = 0.0f;
    float maxAccel2 = 0.0f;
    int activeCount = 0;
    bool dissolvedAny = false;
};

/// Backend-neutral interface; EngineImpl<Exec> implements it for the CPU and for CUDA.
class StepEngine {
  public:
    virtual ~StepEngine() = default;
    /// Sorts particles by cell, rebuilds cell ranges, (re)computes solid volumes when the solid
    /// changed, then density and acceleration. Returns the maxima that fix the next dt.
    virtual StepProbe PrepareStep(float time, bool solidChanged) = 0;
    /// Dissolution (when enabled) at the current state, then integration by dt.
    virtual bool FinishStep(float dt, float time) = 0;
    virtual HostParticles Download() const = 0;
    virtual int ActiveCount() const = 0;
    /// Neighbours within h of each particle, indexed by creation id (-1 for dissolved ones).
    virtual std::vector<int> NeighbourCounts() = 0;
};

struct EngineConfig {
    StepConstants constants;
    GridSpec grid;
    DissolutionParams dissolution;
};

std::unique_ptr<StepEngine> MakeCpuEngine(const EngineConfig& config, const HostParticles& init);
/// Throws strata::Error when the CUDA backend was not built.
std::unique_ptr<StepEngine> MakeCudaEngine(const EngineConfig& config, const HostParticles& init);

/// Bytes the engine allocates for n particles on a grid of `cells` cells.
size_t EngineBytes(size_t particles, size_t cells);

}  // namespace strata

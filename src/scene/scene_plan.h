// Planning a scene before anything is allocated: particle counts, memory and run time from the
// heightfield's profile alone (O(input cells), no lattice), the limits of the backend, and the
// finest spacing that fits them (`sim.spacing = "auto"`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cuda/platform.h"
#include "src/scene/river_corridor.h"
#include "src/scene/scene_builder.h"
#include "src/scene/scene_config.h"
#include "src/scene/terrain_profile.h"
#include "src/strata/strata_model.h"

namespace strata {

/// CPU cost of one particle-step on one core (s), measured: `strata_bench --device cpu --sizes
/// 100000` gave 190.6 ms per step for 112k particles on 2 cores (bench/RESULTS.md).
constexpr double kCpuCoreSecondsPerParticleStep = 3.4e-6;
/// The CPU backend's default particle budget (sim.max_particles = 0): at the measured cost a
/// step takes ~0.7 s on 2 cores, 1000 steps ~12 min.
constexpr size_t kCpuDefaultMaxParticles = 400'000;

/// What a scene at one spacing will need. Counts are estimates (the scene builder makes the
/// exact ones before it allocates particles); tests hold them to the exact counts.
struct ScenePlan {
    double spacing = 0.0, soluteSpacing = 0.0;  ///< fluid and rock spacing (m)
    size_t columnsX = 0, columnsY = 0;          ///< rock lattice columns
    int simLayers = 0;                          ///< lattice layers from the floor to the ceiling
    SceneEstimate counts;                       ///< particles; bytes = the core's memory
    size_t latticeBytes = 0;  ///< the scene builder's classification of the rock lattice
    size_t hostBytes = 0;     ///< host memory: particles and lattice (the CPU core: + bytes)
    double timeStep = 0.0;    ///< the time step at the expected largest speed (s)
    double steps = 0.0;       ///< time steps for sim.duration
    /// A river's reserve enters evenly over the run: on average half of it is active.
    double ParticleSteps() const {
        return (double(counts.Total()) - 0.5 * double(counts.reserve)) * steps;
    }
    /// Expected wall time on the CPU backend with `threads` threads (s), from the measured cost.
    double CpuSeconds(int threads) const;
};

/// The memory and particle budget of a run.
struct PlanLimits {
    Backend backend = Backend::Cpu;
    size_t maxParticles = 0;      ///< 0 = memory alone limits
    size_t hostBytes = 0;         ///< 0 = unknown, not checked
    bool hostBytesGiven = false;  ///< hostBytes is --max-memory, not what the machine has
    size_t deviceBytes = 0;       ///< the backend's memory (the host's for cpu); 0 = not checked
};

/// sim.max_particles (or the backend's default) and the memory the backend has now; the host's
/// (and for cpu the backend's) is `maxMemory` bytes instead where it is given (> 0).
PlanLimits LimitsFor(const SceneConfig& config, Backend backend, size_t maxMemory = 0);

/// Why `plan` does not fit `limits` ("" when it fits).
std::string WhyNotFits(const ScenePlan& plan, const PlanLimits& limits);

/// Plans a scene at any spacing, with the profile's per-entry strata looked up once.
class ScenePlanner {
  public:
    ScenePlanner(const SceneConfig& config, const TerrainProfile& profile);

    /// The plan at fluid spacing `spacing` (the rock spacing keeps the config's ratio).
    ScenePlan Plan(double spacing) const;
    /// The finest spacing >= `finest` whose plan fits (to 1 %); nullopt when none below the
    /// terrain's extent / 8 does.
    std::optional<double> FinestFitting(const PlanLimits& limits, double finest) const;

    /// Mean depth of the water over the wetted terrain (m; 0 when dry).
    double MeanWaterDepth() const { return meanWaterDepth_; }
    double WetArea() const { return wetArea_; }
    const TerrainProfile& profile() const { return profile_; }

  private:
    /// Box walls two layers thick about the lattice, less those buried deeper than `reach`.
    double WallCount(double reach, double zLow, double slabTop, double d) const;

    const SceneConfig& config_;
    const TerrainProfile& profile_;
    double soluteRatio_ = 1.0;
    std::vector<float> fixedTop_;  ///< per entry: top of the non-erodible rock (m)
    std::vector<uint8_t> wet_;     ///< per entry: under still water (water.fill)
    /// per entry: the terrain height where water can reach (WaterReachableColumns), else
    /// 1e30: rock is kept only within reach of these surfaces
    std::vector<float> exposedHeight_;
    std::vector<float> waterTop_;  ///< per wet entry: the water's surface (level or river)
    RiverBanks banks_;             ///< a river's banks, where its levees stand
    double waterHigh_ = 0.0;       ///< the highest water surface (m)
    double exposedLow_ = 0.0;      ///< the lowest terrain the scene samples (m)
    bool river_ = false;  ///< water.fill = river: corridor only, levees, no box walls, a reserve
    double wetArea_ = 0.0, meanWaterDepth_ = 0.0;
};

/// The spacing a run uses: the config's, or for `sim.spacing = "auto"` (0) the finest that fits
/// `limits`, never finer than a third of the input cell nor so coarse that the water is less
/// than 3 particles deep. `why` says what was chosen and why. Throws strata::UsageError (exit 2,
/// before any allocation) when the scene cannot fit, with the figures and the spacing that would,
/// or has no water, with a level that would flood part of it.
struct SpacingChoice {
    double spacing = 0.0, soluteSpacing = 0.0;
    ScenePlan plan;
    std::string why;
};
SpacingChoice ChooseSpacing(const SceneConfig& config, const TerrainProfile& profile,
                            const PlanLimits& limits);

/// "1.23 M fluid + ... particles, 456 MiB on cpu, 789 MiB host; ~3200 steps, ~12 min on cpu".
std::string DescribePlan(const ScenePlan& plan, Backend backend);

}  // namespace strata

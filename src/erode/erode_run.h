// RunErode: the `strata erode` job as a library call (heightmap in, eroded heightmap out).
#pragma once

#include <array>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "src/erode/detached_rock.h"
#include "src/erode/erode_plan.h"
#include "src/erode/loose_rock.h"
#include "src/erode/preset_fit.h"
#include "src/erode/progress.h"
#include "src/erode/river.h"
#include "src/export/eroded_surface.h"
#include "src/export/solid_topology.h"
#include "src/scene/scene_builder.h"
#include "src/scene/scene_config.h"

namespace strata {

struct ErodeOptions {
    std::string input;   ///< heightfield file; empty: the preset generates its terrain
    std::string output;  ///< eroded heightmap file, or the output directory without input
    std::string preset = "coastal-arch";
    std::vector<std::string> overrides;        ///< --set key=value
    std::string format;                        ///< -of (GDAL driver); "" = from the extension
    std::vector<std::string> creationOptions;  ///< -co NAME=VALUE
    std::string masksDir, vdbPath, renderDir;
    std::string device = "auto";
    std::optional<uint32_t> seed;
    bool noDissolution = false;
    std::optional<std::array<int, 4>> srcWin;
    std::optional<std::array<double, 4>> projWin;
    /// --max-memory: host memory the run may use (bytes), checked by the plan and before the
    /// particles are made; 0: what the machine has available (MemAvailable).
    size_t maxMemory = 0;
    /// --checkpoint DIR: the simulation's state goes to DIR every sim.checkpoint_interval
    /// seconds of wall time and when the run is stopped (`interrupted`).
    std::string checkpointDir;
    /// --resume DIR: continue the run whose checkpoint DIR holds (its checkpoints go on to DIR
    /// unless checkpointDir says otherwise). Without `output`, the checkpoint's own options.
    std::string resumeDir;
    /// Polled between steps: a signal number (SIGINT, SIGTERM) stops the run after a final
    /// checkpoint with strata::Interrupted; 0 goes on. Empty: never stops.
    std::function<int()> interrupted;
};

struct ErodeSummary {
    SceneConfig config;
    PresetFit fit;   ///< how the preset was fitted to the input heightfield
    ErodePlan plan;  ///< the spacing chosen and the estimate made before building
    SceneEstimate counts;
    TimeStepStats steps;
    double wallSeconds = 0.0;
    std::string device;
    ErodedSurface eroded;
    ArchReport arch;
    DetachedRock detached;             ///< rock cut loose by the erosion, as it ended
    std::vector<LooseBody> bodies;     ///< the loose pieces that moved (sim.rigid_bodies)
    double bodySeconds = 0.0;          ///< wall s of the bodies' motion and coupling
    LabelCost labelCost;               ///< wall s of labelling the rock as it dissolved
    BodyActivity bodyActivity;         ///< the bodies' sub-steps and sleeps
    RiverReport river;                 ///< water.fill = river: the volume balance
    std::vector<std::string> written;  ///< every file written
    std::string Text() const;          ///< the run summary (also written beside the outputs)
};

class ErodeIo;
struct ErodeScene;

/// Where a run's outputs go (checked before anything runs).
struct ErodePaths {
    bool generated = false;  ///< no input: OUT is a folder for the generated terrain's run
    std::filesystem::path outDir;
    std::string heightmap, masksDir, stem, renderDir, vdbPath;
};

/// The final state of a simulation.
struct SimulationOutcome {
    TimeStepStats stats;
    HostParticles final;
    RockComponents rock;  ///< the rock's connected components at the end
    /// The pieces that came loose and moved as rigid bodies (sim.rigid_bodies), in order.
    std::vector<LooseBody> bodies;
    /// Why loose rock stayed where it came loose (empty: it moved, or none came loose).
    std::string bodiesOff;
    /// Wall seconds of the bodies' motion and coupling, and of labelling the rock (LooseRock).
    double bodySeconds = 0.0;
    LabelCost labelCost;
    BodyActivity bodyActivity;
};

// The job's stages, in order (RunErode calls them; tests may call any).
/// --set overrides, --seed and --no-dissolution, applied to `config`.
void ApplyErodeOptions(SceneConfig& config, const ErodeOptions& o);
/// The preset with ApplyErodeOptions applied.
SceneConfig ConfigureErode(const ErodeOptions& o);
/// The output paths; throws for outputs that could not be written (missing folder, unknown
/// format or creation option, a writer this build lacks) before anything runs.
ErodePaths LocateOutputs(const ErodeOptions& o, const ErodeIo& io);
/// The input heightfield, or the preset's built-in terrain.
Heightfield LoadErodeTerrain(const ErodeOptions& o, const SceneConfig& config, const ErodeIo& io);
/// Fits the preset to an input terrain (not to a `generated` one), resolves water.fill = lake
/// and plans the run, choosing the spacing: into `config` and `summary` (fit, plan), each said.
void PlanErodeRun(ErodeSummary& summary, SceneConfig& config, const ErodeOptions& o, bool generated,
                  const Heightfield& terrain, Backend backend, const MessageFn& say);
/// Samples the scene (raster layer tops read through `io`), saying its counts on `device` and
/// each layer thinner than the rock spacing.
BuiltScene BuildErodeScene(const SceneConfig& config, const Heightfield& terrain, Backend backend,
                           size_t maxMemory, const ErodeIo& io, const std::string& device,
                           const ProgressFn& progress, const MessageFn& say);
/// Runs the core for sim.duration (0 without dissolution), from the scene's start or from
/// `resume` (a checkpoint's state of this scene); `observe` sees every step and may throw to
/// stop the run.
SimulationOutcome SimulateErode(const BuiltScene& scene, const SceneConfig& config,
                                const std::function<void(const Simulation&)>& observe,
                                const ProgressFn& progress,
                                const SimulationState* resume = nullptr);
/// The eroded solid, its arch and detached pieces, into `summary`.
void ReconstructErode(ErodeSummary& summary, const BuiltScene& scene, const SimulationOutcome& run);
/// Heightmap, terrain before (generated), masks, solid and renders, each added to `written`;
/// `progress` (when given) hears the fraction of them written, within the GDAL writes too.
void ExportErode(ErodeSummary& summary, const ErodeOptions& o, const ErodePaths& paths,
                 const ErodeScene& s, const ErodeIo& io, const MessageFn& say,
                 const WriteProgressFn& progress = {});
/// The run's record beside its outputs: STEM.config.toml (summary.config) and
/// STEM.summary.txt, whose wall time counts `wallBefore` seconds (the runs it resumes) and the
/// time since `wallStart`.
void WriteRunRecord(ErodeSummary& summary, const ErodePaths& paths, double wallBefore,
                    std::chrono::steady_clock::time_point wallStart);
/// "scene NAME: N fluid + ... wall particles, M MiB on DEVICE".
std::string DescribeBuiltScene(const BuiltScene& scene, const SceneConfig& config,
                               const std::string& device);

/// Runs the whole job. Throws strata::Error / UsageError (nothing is written on error before
/// the simulation finishes; outputs are written atomically).
ErodeSummary RunErode(const ErodeOptions& options, const ProgressFn& progress,
                      const MessageFn& message);

}  // namespace strata

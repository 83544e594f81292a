// The erode job as named stages: configure, locate outputs, load, plan, build, simulate,
// reconstruct, export. Each is a function of its inputs; what the build can read and write
// comes from ThisBuildsIo() (no #if here).
#include "src/erode/erode_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "src/common/atomic_file.h"
#include "src/common/csv_file.h"
#include "src/common/error.h"
#include "src/erode/erode_checkpoint.h"
#include "src/erode/erode_io.h"
#include "src/erode/erode_plan.h"
#include "src/erode/lake.h"
#include "src/erode/river.h"
#include "src/params/preset_io.h"
#include "src/scene/scene_builder.h"
#include "src/scene/terrain_generators.h"

namespace strata {

namespace fs = std::filesystem;

namespace {

std::string SafeName(std::string s) {
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

const char* SignalName(int signal) {
    return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

/// Stops the run between two steps: a final checkpoint when there is a checkpoint folder, then
/// strata::Interrupted (nothing but time-lapse frames has been written yet).
[[noreturn]] void StopRun(int signal, const Simulation& sim, ErodeCheckpointer* checkpoints,
                          bool frames, const ErodeOptions& o) {
    std::ostringstream m;
    m << "interrupted by " << SignalName(signal) << " at step " << sim.stats().steps
      << " (t = " << sim.time() << " s); nothing was written"
      << (frames ? " but time-lapse frames" : "");
    if (checkpoints && sim.bodyCount() > 0) {
        m << "; rigid bodies cannot be checkpointed yet: " << o.checkpointDir
          << " keeps the last checkpoint from before rock came loose, if one was written";
    } else if (checkpoints) {
        checkpoints->Write(sim);
        m << (frames ? " and" : " but") << " the checkpoint " << checkpoints->file()
          << ": continue with strata erode --resume " << o.checkpointDir;
    } else {
        m << " (--checkpoint DIR keeps a run that is stopped)";
    }
    throw Interrupted(signal, m.str());
}

/// A checkpoint resumes only the run it came from, and only a scene of as many particles.
void CheckResume(const ResumePoint& resume, const ErodeRunIdentity& identity,
                 const BuiltScene& scene, double duration, const MessageFn& say) {
    CheckSameRun(*resume, identity, resume.file);
    if (resume->state.engine.pos.size() != scene.particles.size())
        throw Error(resume.file, "checkpoint of another run: it holds " +
                                     std::to_string(resume->state.engine.pos.size()) +
                                     " particles, the scene " +
                                     std::to_string(scene.particles.size()));
    std::ostringstream m;
    m << "resuming " << resume.file << " at step " << resume->state.stats.steps
      << ", t = " << resume->state.stats.time << " of " << duration << " s";
    say(m.str());
}

/// SimulateErode with the job's work between steps: time-lapse frames (`frameWriter`, may be
/// null; its state goes into every checkpoint), a checkpoint to o.checkpointDir whenever one is
/// due, and a stop when o.interrupted reports a signal.
SimulationOutcome SimulateWithCheckpoints(const ErodeOptions& o, const ErodeScene& s,
                                          const ResumePoint& resume,
                                          const ErodeRunIdentity& identity,
                                          ErodeFrames* frameWriter,
                                          std::chrono::steady_clock::time_point wallStart,
                                          const ProgressFn& progress) {
    const SceneConfig& config = s.config;
    const double duration = config.sim.dissolution ? config.sim.duration : 0.0;
    std::optional<ErodeCheckpointer> checkpoints;
    if (!o.checkpointDir.empty()) {
        fs::create_directories(o.checkpointDir);
        RemoveStaleCheckpointTemps(o.checkpointDir);
        checkpoints.emplace(CheckpointFile(o.checkpointDir), config.sim.checkpointInterval,
                            identity, resume ? WallSecondsOf(*resume) : 0.0, wallStart,
                            frameWriter);
    }
    return SimulateErode(
        s.scene, config,
        [&](const Simulation& sim) {
            if (frameWriter) frameWriter->Observe(sim);
            // After the last step the outputs follow at once: no checkpoint, no stop.
            if (sim.time() >= duration - 1e-9) return;
            if (const int signal = o.interrupted ? o.interrupted() : 0; signal != 0)
                StopRun(signal, sim, checkpoints ? &*checkpoints : nullptr, frameWriter != nullptr,
                        o);
            // Rigid bodies are not saved yet: the last checkpoint before rock came loose stays.
            if (checkpoints && sim.bodyCount() == 0 && checkpoints->Due()) checkpoints->Write(sim);
        },
        progress, resume ? &resume->state : nullptr);
}

}  // namespace

void ApplyErodeOptions(SceneConfig& config, const ErodeOptions& o) {
    for (const std::string& kv : o.overrides) ApplyOverride(config, kv);
    if (o.seed) config.seed = *o.seed;
    if (o.noDissolution) config.sim.dissolution = false;
}

SceneConfig ConfigureErode(const ErodeOptions& o) {
    SceneConfig config = LoadPreset(o.preset);
    ApplyErodeOptions(config, o);
    return config;
}

ErodePaths LocateOutputs(const ErodeOptions& o, const ErodeIo& io) {
    if (o.output.empty()) throw UsageError("OUT", "no output given");
    if (!o.input.empty()) RefuseToOverwriteInput(o.output, o.input);
    if (!o.renderDir.empty() && !io.WritesRenders())
        throw UsageError("--render", "this strata was built without OSMesa (STRATA_CORE_ONLY)");
    if (!o.vdbPath.empty() && !io.WritesSolids())
        throw UsageError("--vdb", "this strata was built without OpenVDB (STRATA_CORE_ONLY)");
    ErodePaths p;
    p.generated = o.input.empty();
    // A directory for generated terrains, beside OUT for an input file.
    p.outDir = p.generated ? fs::path(o.output) : fs::path(o.output).parent_path();
    p.heightmap = p.generated ? (p.outDir / ("heightmap" + io.MaskExtension())).string() : o.output;
    p.masksDir = !o.masksDir.empty() ? o.masksDir
                 : p.generated       ? (p.outDir / "masks").string()
                                     : "";
    p.stem = p.generated ? (p.outDir / "run").string() : o.output;
    p.renderDir = !o.renderDir.empty()                ? o.renderDir
                  : p.generated && io.WritesRenders() ? (p.outDir / "render").string()
                                                      : "";
    p.vdbPath = !o.vdbPath.empty()                 ? o.vdbPath
                : p.generated && io.WritesSolids() ? (p.outDir / "solid.vdb").string()
                                                   : "";
    // Fail in the first second what would fail after the simulation.
    if (!p.generated && !p.outDir.empty() && !fs::is_directory(p.outDir))
        throw Error(o.output, "the output folder " + p.outDir.string() + " does not exist");
    if (p.generated && fs::exists(p.outDir) && !fs::is_directory(p.outDir))
        throw Error(o.output,
                    "exists and is not a folder (without an input, OUT is the output folder)");
    io.CheckHeightmapOutput(o, p.heightmap);
    return p;
}

Heightfield LoadErodeTerrain(const ErodeOptions& o, const SceneConfig& config, const ErodeIo& io) {
    if (!o.input.empty()) return io.ReadTerrain(o, config);
    if (config.terrain.kind.empty())
        throw UsageError("terrain.generator", "preset '" + config.name +
                                                  "' has no built-in terrain: give an input "
                                                  "heightfield (strata erode IN OUT --preset " +
                                                  config.name + ")");
    return GenerateTerrain(config.terrain, config.seed);
}

SimulationOutcome SimulateErode(const BuiltScene& scene, const SceneConfig& config,
                                const std::function<void(const Simulation&)>& observe,
                                const ProgressFn& progress, const SimulationState* resume) {
    Simulation sim(scene.sim, scene.particles);
    if (resume) sim.RestoreState(*resume);
    const double duration = config.sim.dissolution ? config.sim.duration : 0.0;
    SimulationOutcome out;
    if (!config.sim.rigidBodies)
        out.bodiesOff = "sim.rigid_bodies = false";
    else if (scene.sim.sph.solver == PressureSolver::Dfsph)
        out.bodiesOff = "dfsph does not move rigid bodies yet";
    // The memory plan counted the bodies' arrays by the same rule (BodiesMayMove).
    std::optional<LooseRock> loose;
    if (BodiesMayMove(config.sim))
        loose.emplace(sim, scene, config.sim.rockDensity, kRockFriction, config.sim.bodiesSleep);
    while (sim.time() < duration - 1e-9) {
        if (loose)
            loose->Step(duration);
        else
            sim.Step(duration);
        if (observe) observe(sim);
        if (progress && !progress({"simulating", sim.time() / duration, sim.time(), duration,
                                   sim.stats().steps}))
            break;
    }
    sim.LabelRock();
    out.stats = sim.stats();
    out.final = sim.Snapshot();
    out.rock = sim.RockLabels();
    if (loose) {
        out.bodies = loose->Bodies(out.final);
        out.bodySeconds = loose->bodySeconds();
        out.labelCost = loose->labelCost();
        out.bodyActivity = loose->activity();
    }
    return out;
}

void ReconstructErode(ErodeSummary& summary, const BuiltScene& scene,
                      const SimulationOutcome& run) {
    summary.eroded = ComputeErodedSurface(scene, run.final);
    summary.arch = FindArch(summary.eroded.solid);
    summary.detached = DescribeDetachedRock(run.rock, scene.lattice.spacing, run.bodiesOff);
    summary.bodies = run.bodies;
    summary.bodySeconds = run.bodySeconds;
    summary.labelCost = run.labelCost;
    summary.bodyActivity = run.bodyActivity;
    if (scene.sim.forces.openRiver.enabled)
        summary.river = MeasureRiverBalance(run.final, scene.counts.fluid, scene.counts.reserve,
                                            scene.sim.sph.spacing);
}

namespace {
/// The export's progress over its outputs, written in turn: output k of n reports k / n as it
/// starts and (k + f) / n while a GDAL write has done f of it. It reports, never cancels: an
/// interrupt is honoured once every output is whole (RunErode).
class ExportShares {
  public:
    ExportShares(const WriteProgressFn& report, int outputs) : report_(report), outputs_(outputs) {}
    /// The progress of the next output.
    WriteProgressFn Next() {
        if (!report_) return {};
        const int k = next_++;
        report_(double(k) / outputs_);
        return [this, k](double f) { return report_((k + f) / outputs_); };
    }
    /// Every output written.
    void Done() const {
        if (report_) report_(1.0);
    }

  private:
    const WriteProgressFn& report_;
    int outputs_;
    int next_ = 0;
};
}  // namespace

void ExportErode(ErodeSummary& summary, const ErodeOptions& o, const ErodePaths& p,
                 const ErodeScene& s, const ErodeIo& io, const MessageFn& say,
                 const WriteProgressFn& progress) {
    const Heightfield& terrain = s.terrain;
    const ErodedSurface& e = summary.eroded;
    const int masks = p.masksDir.empty() ? 0 : 3 + std::max(int(e.dissolvedPerLayer.size()) - 1, 0);
    ExportShares shares(progress, 1 + int(p.generated) + masks + int(!p.vdbPath.empty()) +
                                      int(!p.renderDir.empty()));
    // Heightmap at the input's own resolution and georeferencing.
    const Heightfield eroded = ErodedHeightfield(terrain, e);
    io.WriteHeightmap(eroded, p.heightmap, o, say, shares.Next());
    summary.written.push_back(p.heightmap);
    if (p.generated) {
        const std::string before = (p.outDir / ("terrain_before" + io.MaskExtension())).string();
        io.WriteTerrain(terrain, before, shares.Next());
        summary.written.push_back(before);
    }
    if (!p.masksDir.empty()) {
        fs::create_directories(p.masksDir);
        auto write = [&](const std::vector<float>& onInputGrid, const std::string& name) {
            const std::string path = (fs::path(p.masksDir) / (name + io.MaskExtension())).string();
            io.WriteMask(terrain, onInputGrid, path, shares.Next());
            summary.written.push_back(path);
        };
        auto mask = [&](const std::vector<float>& perColumn, float outside,
                        const std::string& name) {
            write(ToInputGrid(terrain, e, perColumn, outside), name);
        };
        write(ErosionDepth(terrain, eroded), "erosion_depth");
        mask(e.dissolvedThickness, 0.0f, "dissolved_thickness");
        mask(e.exposedLayer, -1.0f, "exposed_layer");
        for (size_t l = 0; l + 1 < e.dissolvedPerLayer.size(); ++l)
            mask(e.dissolvedPerLayer[l], 0.0f, "dissolved_" + SafeName(e.layers[l].name));
    }
    std::shared_ptr<const ErodeSolid> solid;
    if (!p.vdbPath.empty()) {
        shares.Next();
        solid = io.WriteSolid(p.vdbPath, s, e);
        summary.written.push_back(p.vdbPath);
    }
    if (!p.renderDir.empty()) {
        shares.Next();
        io.WriteRenders(p.renderDir, solid.get(), s, e, eroded, summary.written);
    }
    shares.Done();
}

void PlanErodeRun(ErodeSummary& summary, SceneConfig& config, const ErodeOptions& o, bool generated,
                  const Heightfield& terrain, Backend backend, const MessageFn& say) {
    if (!generated) {
        summary.fit = FitToInput(
            config, o.preset, [&](SceneConfig& c) { ApplyErodeOptions(c, o); }, terrain);
        say(summary.fit.Text());
    }
    if (const std::string lake = ResolveLake(config, terrain); !lake.empty()) say(lake);
    if (const std::string river = ResolveRiver(config, terrain); !river.empty()) say(river);
    UseAutoSpacingOnInput(config, o.preset, o.overrides, !generated);
    summary.plan = PlanErode(config, terrain, backend, o.maxMemory);
    say(summary.plan.Text());
}

BuiltScene BuildErodeScene(const SceneConfig& config, const Heightfield& terrain, Backend backend,
                           size_t maxMemory, const ErodeIo& io, const std::string& device,
                           const ProgressFn& progress, const MessageFn& say) {
    if (progress) progress({"sampling", 0.0, 0.0, config.sim.duration, 0});
    BuiltScene scene = BuildScene(config, terrain, backend, backend == Backend::Cpu ? maxMemory : 0,
                                  io.RasterTops(config, terrain));
    say(DescribeBuiltScene(scene, config, device));
    for (const std::string& thin : scene.thinLayers)
        say("warning: layer '" + thin + "' is thinner than the rock spacing " +
            std::to_string(scene.lattice.spacing) + " m somewhere: it is sampled coarsely");
    return scene;
}

void WriteRunRecord(ErodeSummary& summary, const ErodePaths& paths, double wallBefore,
                    std::chrono::steady_clock::time_point wallStart) {
    WriteFileAtomically(paths.stem + ".config.toml", WriteEffectiveConfig(summary.config));
    summary.written.push_back(paths.stem + ".config.toml");
    if (!summary.bodies.empty()) {
        WriteCsv(paths.stem + ".bodies.csv", kBodyTrackHeader, BodyTrackRows(summary.bodies));
        summary.written.push_back(paths.stem + ".bodies.csv");
    }
    summary.wallSeconds =
        wallBefore +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    WriteFileAtomically(paths.stem + ".summary.txt", summary.Text());
    summary.written.push_back(paths.stem + ".summary.txt");
}

std::string ErodeSummary::Text() const {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(3);
    s << "strata erode: preset " << config.name << " on " << device << "\n";
    s << "particles: " << counts.fluid << " fluid, " << counts.solute << " rock (erodible), "
      << counts.shell << " rock shell, " << counts.boundary << " walls";
    if (counts.reserve > 0) s << ", " << counts.reserve << " river reserve";
    s << "; " << double(counts.bytes) / (1 << 20) << " MiB\n";
    if (fit.applied) s << fit.Text() << "\n";
    s << plan.choice.why << "\n";
    s << "simulated " << steps.time << " s in " << steps.steps << " steps (dt " << steps.dtMin
      << ".." << steps.dtMax << " s), wall " << wallSeconds << " s, solver "
      << PressureSolverName(config.sim.solver);
    if (steps.densityIterations > 0)
        s << " (" << double(steps.densityIterations) / double(std::max(steps.steps, 1L))
          << " density iterations per step, " << steps.unconvergedSolves << " unconverged)";
    s << "\n";
    // WCSPH's density error grows as Mach^2: at c0 = 10 vmax it stays near 1 %.
    const double mach = steps.maxSpeed / (10.0 * std::max(config.sim.maxSpeed, 0.1));
    s << "fastest water " << steps.maxSpeed << " m/s = Mach " << mach << " (sound speed 10 x "
      << "sim.max_speed)";
    if (mach > 0.1) s << ": above 0.1, compression exceeds ~1 %; raise sim.max_speed";
    s << "\n";
    if (steps.clampedAtDomain > 0)
        s << "water held at the domain's faces: " << steps.clampedAtDomain
          << " particle-steps (it would have left the simulated box; none was lost)\n";
    if (river.river) s << river.Text() << "\n";
    s << "dissolved particles: " << eroded.dissolvedParticles << "\n";
    s << "layer                  sampled_m3  dissolved_m3  fraction\n";
    for (const LayerTally& t : eroded.layers) {
        s << "  " << t.name;
        for (size_t k = t.name.size(); k < 20; ++k) s << ' ';
        s << "  " << t.sampledVolume << "  " << t.dissolvedVolume << "  "
          << (t.sampledVolume > 0 ? t.dissolvedVolume / t.sampledVolume : 0.0) << "\n";
    }
    s << "arch: " << (arch.found ? "FOUND" : "none") << " (" << arch.summary << ")\n";
    s << "detached rock: " << detached.Summary() << "\n";
    if (!bodies.empty())
        s << LooseBodiesText(bodies, steps.time) << "  their cost: " << bodySeconds
          << " s wall for their motion and coupling (" << bodyActivity.substeps
          << " contact sub-steps; asleep " << bodyActivity.sleeps << " times, woken "
          << bodyActivity.wakes << "), " << labelCost.Total()
          << " s for labelling the rock and the ground (" << labelCost.labellings
          << " labellings: the components " << labelCost.components
          << " s, the rock left, the ground and the bodies' reshapes " << labelCost.update
          << " s of which the ground's first build " << labelCost.groundBuild << " s, new pieces "
          << labelCost.pieces << " s)\n";
    for (const std::string& w : written) s << "wrote " << w << "\n";
    return s.str();
}

ErodeSummary RunErode(const ErodeOptions& given, const ProgressFn& progress,
                      const MessageFn& message) {
    const auto wallStart = std::chrono::steady_clock::now();
    auto say = [&](const std::string& m) {
        if (message) message(m);
    };
    const ErodeIo& io = ThisBuildsIo();
    // A resumed run reads its checkpoint first: without paths, its options are the checkpoint's.
    const ResumePoint resume = ReadResumePoint(given);
    const ErodeOptions o = resume ? ResumedOptions(given, resume) : given;
    ErodeSummary summary;
    SceneConfig config = ConfigureErode(o);
    const ErodePaths paths = LocateOutputs(o, io);
    const bool frames = !paths.renderDir.empty() && config.sim.frameInterval > 0;
    CheckCheckpointOptions(o, resume);
    const Backend backend = ResolveBackend(o.device);
    summary.device = DeviceDescription(backend);

    const Heightfield terrain = LoadErodeTerrain(o, config, io);
    io.ReadRiverMask(config, terrain);
    PlanErodeRun(summary, config, o, paths.generated, terrain, backend, say);
    if (paths.generated) fs::create_directories(paths.outDir);
    const BuiltScene scene =
        BuildErodeScene(config, terrain, backend, o.maxMemory, io, summary.device, progress, say);
    summary.counts = scene.counts;

    const ErodeScene s{config, scene, terrain};
    const double duration = config.sim.dissolution ? config.sim.duration : 0.0;
    const ErodeRunIdentity identity = IdentifyRun(o, config, terrain, scene, backend);
    if (resume) CheckResume(resume, identity, scene, duration, say);
    const std::unique_ptr<ErodeFrames> frameWriter =
        frames ? io.FrameWriter(paths.renderDir, s, summary.written) : nullptr;
    if (frameWriter && resume) ResumeFrames(*frameWriter, resume, say);
    const SimulationOutcome run =
        SimulateWithCheckpoints(o, s, resume, identity, frameWriter.get(), wallStart, progress);
    summary.steps = run.stats;

    const WriteProgressFn exporting = [&](double fraction) {
        return !progress ||
               progress({"exporting", fraction, summary.steps.time, duration, summary.steps.steps});
    };
    exporting(0.0);
    ReconstructErode(summary, scene, run);
    summary.config = config;
    if (summary.river.river)  // the target: eroded cells within 3 cells of the D8 path
        MeasureErosionAlongPath(summary.river, summary.eroded, config.water.river,
                                3.0 * std::max(terrain.cellSizeX, terrain.cellSizeY));
    ExportErode(summary, o, paths, s, io, say, exporting);
    WriteRunRecord(summary, paths, resume ? WallSecondsOf(*resume) : 0.0, wallStart);
    // The run is complete: its checkpoint would only resume what is done.
    if (!o.checkpointDir.empty()) RemoveCheckpoint(o.checkpointDir);
    if (const int signal = o.interrupted ? o.interrupted() : 0; signal != 0)
        throw Interrupted(signal, std::string(SignalName(signal)) +
                                      " after the simulation: every output was written whole");
    return summary;
}

std::string DescribeBuiltScene(const BuiltScene& scene, const SceneConfig& config,
                               const std::string& device) {
    std::ostringstream m;
    m << "scene " << config.name << ": " << scene.counts.fluid << " fluid + " << scene.counts.solute
      << " erodible rock + " << scene.counts.shell << " rock shell + " << scene.counts.boundary
      << " wall particles";
    if (scene.counts.reserve > 0) m << " + " << scene.counts.reserve << " river reserve";
    m << ", " << scene.counts.bytes / (1 << 20) << " MiB on " << device;
    return m.str();
}

}  // namespace strata

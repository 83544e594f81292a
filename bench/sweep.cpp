// strata_sweep: speed against error (issue 6). Reference scenes over particle spacing, CFL
// number and pressure solver: wall time, particle-steps/s and the error against the finest run.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "src/cli/option_checks.h"
#include "src/common/atomic_file.h"
#include "src/common/error.h"
#include "src/common/exit_status.h"
#include "src/common/format_number.h"
#include "src/erode/erode_run.h"
#include "src/params/preset_io.h"
#include "src/scene/terrain_generators.h"
#include "src/validation/validation.h"

#if !defined(STRATA_SWEEP_PLOT_SCRIPT)
#define STRATA_SWEEP_PLOT_SCRIPT "bench/sweep_plot.gp"
#endif

namespace strata {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kDamBreak = "dam-break";
/// The dam break's column width L (m, src/validation/dam_break.cpp): spacing = L / resolution.
constexpr double kDamBreakColumnWidth = 0.5;

struct SweepOptions {
    std::string device = "cpu";
    std::vector<std::string> scenes{"coastal-arch", "river-bed", kDamBreak};
    std::vector<double> spacings{0.7, 0.5, 0.4};  ///< m, presets
    std::vector<int> resolutions{12, 16, 20};     ///< L/d, dam break
    std::vector<double> cfls{0.4, 0.1};
    std::vector<std::string> solvers{"wcsph", "dfsph"};
    double duration = 6.0;  ///< simulated s, presets (the dam break always runs to T = 3)
    double dtMax = 0.0;     ///< s, presets' largest time step (0 = the preset's own)
    std::string out = "out/sweep";
    std::string plotScript = STRATA_SWEEP_PLOT_SCRIPT;
};

/// One point of the sweep.
struct RunSpec {
    std::string scene, solver;
    double spacing = 0.0;  ///< m (dam break: L / resolution)
    int resolution = 0;    ///< dam break: particles across L; 0 for presets
    double cfl = 0.0;
    bool reference = false;
    std::string id;  ///< directory name under DIR/runs
};

/// What one run measured, and its error against the scene's reference run.
struct RunResult {
    RunSpec spec;
    bool ok = false;
    std::string status = "not run";
    std::string device;
    double load = kNaN;  ///< 1-minute load average when the run started (shared machines)
    size_t particles = 0;
    long steps = 0;
    double dtMin = kNaN, dtMax = kNaN;  ///< adaptive step range (s): dtMax = 5 ms means capped
    double simulatedSeconds = 0.0;
    double wallSeconds = kNaN;      ///< the whole call: scene building, simulation, export
    double stepLoopSeconds = kNaN;  ///< presets: steps 2..N; dam break: the whole call
    double particleStepsPerSecond = kNaN;
    std::string runDir;
    // Presets.
    std::vector<LayerTally> layers;
    Heightfield before, after;  ///< on the input grid
    double maxLoweringM = kNaN;
    std::optional<bool> arch;
    // Dam break.
    double frontMaxRelError = kNaN;          ///< against Martin & Moyce (the validation's metric)
    std::vector<std::vector<double>> front;  ///< (T, Z) series
    // Against the reference run (NaN where there is none).
    double heightRmseM = kNaN, heightMaxAbsM = kNaN;
    double dissolvedM3 = kNaN, volumeAbsDiffM3 = kNaN, volumeRelDiff = kNaN;
    std::string volumeDiffPerLayer;
    std::optional<bool> archOfReference;
    double frontVsReference = kNaN;  ///< max |Z - Z_ref| / Z_ref over the series
};

/// A table or CSV cell: "0.45" for 0.45, "16" for 16, empty for NaN (not measured).
std::string Num(double v, int digits = 4) { return std::isnan(v) ? "" : FormatNumber(v, digits); }

std::string Join(const std::vector<std::string>& items, const std::string& sep) {
    std::string s;
    for (size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
    return s;
}

/// A text field safe for the CSV (quoted) and for gnuplot (which does not split on quotes).
std::string CsvText(std::string s) {
    for (char& c : s)
        if (c == ',' || c == '"' || c == '\n') c = c == ',' ? ';' : ' ';
    return "\"" + s + "\"";
}

// --- The solver axis ----------------------------------------------------------------------

/// Routes the dam break's pressure solver choice into its validation options (an unknown name
/// is a usage error naming --solvers).
void SetDamBreakSolver(ValidationOptions& options, const std::string& solver) {
    options.solver = ParsePressureSolver(solver, "--solvers");
}

/// The preset overrides of one run; `dtMax` > 0 replaces the preset's largest time step.
std::vector<std::string> PresetOverrides(const RunSpec& r, double duration, double dtMax) {
    std::vector<std::string> o{"sim.spacing=" + Num(r.spacing, 9), "sim.cfl=" + Num(r.cfl, 9),
                               "sim.duration=" + Num(duration, 9), "sim.solver=" + r.solver};
    if (dtMax > 0) o.push_back("sim.dt_max=" + Num(dtMax, 9));
    return o;
}

// --- The plan -----------------------------------------------------------------------------

RunSpec Spec(const std::string& scene, const std::string& solver, double spacing, double cfl) {
    RunSpec r;
    r.scene = scene;
    r.solver = solver;
    r.spacing = spacing;
    r.cfl = cfl;
    return r;
}

std::string RunId(const RunSpec& r) {
    std::string id = r.scene + "_" + r.solver + "_";
    id += r.resolution > 0 ? "r" + std::to_string(r.resolution) : "s" + Num(r.spacing, 6);
    return id + "_c" + Num(r.cfl, 6);
}

/// Every run of the sweep, each scene's reference first (the finest spacing, the smallest CFL,
/// the first solver listed), then coarse to fine. Refuses bad values and solvers before
/// anything runs, so a long sweep does not stop at its last scene.
std::vector<RunSpec> PlanRuns(const SweepOptions& o) {
    if (o.scenes.empty() || o.cfls.empty() || o.solvers.empty())
        throw UsageError("--scenes/--cfls/--solvers", "give at least one value each");
    for (double c : o.cfls)
        if (!(c > 0.0 && c <= 1.0)) throw UsageError("--cfls", "CFL numbers lie in (0, 1]");
    for (double s : o.spacings)
        if (!(s > 0.0)) throw UsageError("--spacings", "spacings must be positive");
    for (int r : o.resolutions)
        if (r < 4) throw UsageError("--resolutions", "resolutions are at least 4 (L/d)");
    if (!(o.duration > 0.0)) throw UsageError("--duration", "must be positive");
    const double minCfl = *std::min_element(o.cfls.begin(), o.cfls.end());

    std::vector<RunSpec> plan;
    for (const std::string& scene : o.scenes) {
        const bool dam = scene == kDamBreak;
        std::vector<RunSpec> runs;
        if (dam) {
            if (o.resolutions.empty()) throw UsageError("--resolutions", "none given");
            ValidationOptions probe;
            for (const std::string& solver : o.solvers) SetDamBreakSolver(probe, solver);
            const int finest = *std::max_element(o.resolutions.begin(), o.resolutions.end());
            for (const std::string& solver : o.solvers)
                for (double cfl : o.cfls)
                    for (int res : o.resolutions) {
                        RunSpec r = Spec(scene, solver, kDamBreakColumnWidth / res, cfl);
                        r.resolution = res;
                        r.reference = solver == o.solvers.front() && res == finest && cfl == minCfl;
                        runs.push_back(r);
                    }
        } else {
            if (o.spacings.empty()) throw UsageError("--spacings", "none given");
            const double finest = *std::min_element(o.spacings.begin(), o.spacings.end());
            SceneConfig config = LoadPreset(scene);  // an unknown preset is refused here
            if (config.terrain.kind.empty())
                throw UsageError("--scenes", "preset '" + scene + "' needs an input file");
            for (const std::string& solver : o.solvers)
                for (double cfl : o.cfls)
                    for (double s : o.spacings) {
                        RunSpec r = Spec(scene, solver, s, cfl);
                        r.reference = solver == o.solvers.front() && s == finest && cfl == minCfl;
                        SceneConfig check = config;  // bad values fail now, not mid-sweep
                        for (const std::string& kv : PresetOverrides(r, o.duration, o.dtMax))
                            ApplyOverride(check, kv);
                        runs.push_back(r);
                    }
        }
        // Reference first (errors are known as soon as a run ends), then cheap to dear: the
        // cost goes as 1 / (cfl d^4) for the presets (3-D), 1 / (cfl d^3) for the dam break.
        const double power = dam ? 3.0 : 4.0;
        auto cost = [&](const RunSpec& r) { return 1.0 / (r.cfl * std::pow(r.spacing, power)); };
        std::stable_sort(runs.begin(), runs.end(), [&](const RunSpec& a, const RunSpec& b) {
            if (a.reference != b.reference) return a.reference;
            return cost(a) < cost(b);
        });
        for (RunSpec& r : runs) r.id = RunId(r);
        plan.insert(plan.end(), runs.begin(), runs.end());
    }
    return plan;
}

// --- Running ------------------------------------------------------------------------------

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

void RunPreset(const SweepOptions& o, RunResult& r) {
    ErodeOptions e;
    e.preset = r.spec.scene;
    e.output = r.runDir;
    e.device = o.device;
    e.overrides = PresetOverrides(r.spec, o.duration, o.dtMax);
    // Step-loop timing from the progress callback, which runs after every step.
    using Clock = std::chrono::steady_clock;
    std::optional<Clock::time_point> firstStep, lastStep;
    long firstSteps = 0, lastSteps = 0;
    const ProgressFn progress = [&](const ProgressInfo& p) {
        if (p.phase != "simulating") return true;
        const auto now = Clock::now();
        if (!firstStep) {
            firstStep = now;
            firstSteps = p.steps;
        }
        lastStep = now;
        lastSteps = p.steps;
        return true;
    };
    const MessageFn message = [](const std::string& m) { std::cout << "    " << m << "\n"; };
    const auto t0 = Clock::now();
    const ErodeSummary s = RunErode(e, progress, message);
    r.wallSeconds = Seconds(t0, Clock::now());
    r.device = s.device;
    r.particles = s.counts.Total();
    r.steps = s.steps.steps;
    r.simulatedSeconds = s.steps.time;
    r.dtMin = s.steps.dtMin;
    r.dtMax = s.steps.dtMax;
    if (firstStep && lastSteps > firstSteps) {
        r.stepLoopSeconds = Seconds(*firstStep, *lastStep);
        r.particleStepsPerSecond = double(r.particles) * double(lastSteps - firstSteps) /
                                   std::max(r.stepLoopSeconds, 1e-9);
    } else {
        r.stepLoopSeconds = r.wallSeconds;
        r.particleStepsPerSecond = double(r.particles) * double(r.steps) / r.wallSeconds;
    }
    r.layers = s.eroded.layers;
    r.dissolvedM3 = 0.0;
    for (const LayerTally& t : r.layers) r.dissolvedM3 += t.dissolvedVolume;
    r.arch = s.arch.found;
    // The heightmap RunErode wrote, rebuilt in memory on the same input grid (the terrain is
    // generated, so it does not depend on the run's spacing).
    r.before = GenerateTerrain(s.config.terrain, s.config.seed);
    r.after = ErodedHeightfield(r.before, s.eroded);
    r.maxLoweringM = 0.0;
    for (size_t c = 0; c < r.before.CellCount(); ++c)
        if (r.before.valid[c])
            r.maxLoweringM = std::max(r.maxLoweringM, double(r.before.z[c]) - double(r.after.z[c]));
}

std::vector<std::vector<double>> ReadSeries(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw Error(path, "cannot read the dam-break series");
    std::vector<std::vector<double>> rows;
    std::string line;
    std::getline(f, line);  // header "T,Z"
    while (std::getline(f, line)) {
        const size_t comma = line.find(',');
        if (comma == std::string::npos) continue;
        double t = 0, z = 0;
        const char* b = line.data();
        if (std::from_chars(b, b + comma, t).ec != std::errc() ||
            std::from_chars(b + comma + 1, b + line.size(), z).ec != std::errc())
            throw Error(path, "bad line '" + line + "'");
        rows.push_back({t, z});
    }
    return rows;
}

void RunDamBreakPoint(const SweepOptions& o, RunResult& r) {
    ValidationOptions v;
    v.backend = ResolveBackend(o.device);
    v.resolution = r.spec.resolution;
    v.cfl = float(r.spec.cfl);
    v.quiet = true;
    v.csvPath = (fs::path(r.runDir) / "front.csv").string();
    SetDamBreakSolver(v, r.spec.solver);
    const auto t0 = std::chrono::steady_clock::now();
    const ValidationResult vr = RunValidation(kDamBreak, v);
    r.wallSeconds = Seconds(t0, std::chrono::steady_clock::now());
    r.stepLoopSeconds = r.wallSeconds;
    r.device = DeviceDescription(v.backend);
    r.frontMaxRelError = vr.value;
    r.front = ReadSeries(v.csvPath);
    // The series is in T = t sqrt(2 g / L).
    const double timeScale = std::sqrt(2.0 * 9.81 / kDamBreakColumnWidth);
    r.simulatedSeconds = r.front.empty() ? 0.0 : r.front.back()[0] / timeScale;
    WriteFileAtomically((fs::path(r.runDir) / "validation.txt").string(),
                        vr.table + vr.Verdict() + "\n");
    // Counts and time steps come as the validation's figures (ValidationResult::figures).
    r.particles = size_t(vr.Figure("particles"));
    r.steps = long(vr.Figure("steps"));
    r.particleStepsPerSecond = double(r.particles) * double(r.steps) / r.wallSeconds;
    r.dtMin = vr.Figure("dt_min");
    r.dtMax = vr.Figure("dt_max");
}

// --- Errors against the reference ---------------------------------------------------------

double Interpolate(const std::vector<std::vector<double>>& s, double t) {
    if (s.empty()) return kNaN;
    if (t <= s.front()[0]) return s.front()[1];
    for (size_t i = 1; i < s.size(); ++i)
        if (s[i][0] >= t) {
            const double w = (t - s[i - 1][0]) / std::max(s[i][0] - s[i - 1][0], 1e-12);
            return s[i - 1][1] * (1.0 - w) + s[i][1] * w;
        }
    return s.back()[1];
}

void CompareWithReference(RunResult& r, const RunResult& ref) {
    if (!r.ok || !ref.ok) return;
    if (r.spec.resolution > 0) {
        // Largest relative difference of the front over the whole series (Z >= 1: the front
        // starts at the column's edge), the validation's measure applied at every sample.
        double worst = 0.0;
        for (const auto& p : r.front) {
            const double z = Interpolate(ref.front, p[0]);
            worst = std::max(worst, std::fabs(p[1] - z) / std::max(z, 1e-9));
        }
        r.frontVsReference = r.front.empty() ? kNaN : worst;
        return;
    }
    // Heightmaps cell by cell on the shared input grid.
    if (r.after.width == ref.after.width && r.after.height == ref.after.height) {
        double sum = 0.0, worst = 0.0;
        size_t n = 0;
        for (size_t c = 0; c < r.after.CellCount(); ++c) {
            if (!r.after.valid[c] || !ref.after.valid[c]) continue;
            const double d = double(r.after.z[c]) - double(ref.after.z[c]);
            sum += d * d;
            worst = std::max(worst, std::fabs(d));
            ++n;
        }
        if (n > 0) r.heightRmseM = std::sqrt(sum / double(n)), r.heightMaxAbsM = worst;
    }
    // Eroded volume per layer (same preset: same layers in the same order).
    std::vector<std::string> parts;
    double absDiff = 0.0, refTotal = 0.0;
    for (size_t l = 0; l < r.layers.size() && l < ref.layers.size(); ++l) {
        const double d = r.layers[l].dissolvedVolume - ref.layers[l].dissolvedVolume;
        absDiff += std::fabs(d);
        refTotal += ref.layers[l].dissolvedVolume;
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s %+.3g", r.layers[l].name.c_str(), d);
        parts.push_back(buf);
    }
    r.volumeAbsDiffM3 = absDiff;
    r.volumeRelDiff = refTotal > 0 ? absDiff / refTotal : kNaN;
    r.volumeDiffPerLayer = Join(parts, "; ");
    r.archOfReference = ref.arch;
}

// --- Output -------------------------------------------------------------------------------

/// Table order: scene (as listed), solver (as listed), CFL large to small, coarse to fine.
std::vector<const RunResult*> TableOrder(const SweepOptions& o, const std::vector<RunResult>& rs) {
    std::vector<const RunResult*> t;
    for (const RunResult& r : rs) t.push_back(&r);
    auto index = [](const std::vector<std::string>& v, const std::string& x) {
        return std::find(v.begin(), v.end(), x) - v.begin();
    };
    std::stable_sort(t.begin(), t.end(), [&](const RunResult* a, const RunResult* b) {
        const auto sa = index(o.scenes, a->spec.scene), sb = index(o.scenes, b->spec.scene);
        if (sa != sb) return sa < sb;
        const auto va = index(o.solvers, a->spec.solver), vb = index(o.solvers, b->spec.solver);
        if (va != vb) return va < vb;
        if (a->spec.cfl != b->spec.cfl) return a->spec.cfl > b->spec.cfl;
        return a->spec.spacing > b->spec.spacing;
    });
    return t;
}

std::string YesNo(const std::optional<bool>& b) { return b ? (*b ? "yes" : "no") : ""; }

std::string FormatCsv(const SweepOptions& o, const std::vector<RunResult>& rs) {
    std::ostringstream s;
    s << "scene,solver,spacing_m,resolution,cfl,reference,ok,particles,steps,dt_min_s,dt_max_s,"
         "simulated_s,wall_s,load1,"
         "step_loop_s,psteps_per_s,height_rmse_m,height_maxabs_m,max_lowering_m,dissolved_m3,"
         "dvol_abs_m3,dvol_rel,arch,arch_ref,front_max_rel_error,front_vs_ref,dvol_per_layer_m3,"
         "device,status,run_dir\n";
    for (const RunResult* r : TableOrder(o, rs)) {
        const RunSpec& p = r->spec;
        s << p.scene << "," << p.solver << "," << Num(p.spacing, 6) << ","
          << (p.resolution > 0 ? std::to_string(p.resolution) : "") << "," << Num(p.cfl, 6) << ","
          << (p.reference ? 1 : 0) << "," << (r->ok ? 1 : 0) << "," << r->particles << ","
          << r->steps << "," << Num(r->dtMin, 4) << "," << Num(r->dtMax, 4) << ","
          << Num(r->simulatedSeconds, 6) << "," << Num(r->wallSeconds, 6) << "," << Num(r->load, 3)
          << "," << Num(r->stepLoopSeconds, 6) << "," << Num(r->particleStepsPerSecond, 6) << ","
          << Num(r->heightRmseM, 6) << "," << Num(r->heightMaxAbsM, 6) << ","
          << Num(r->maxLoweringM, 6) << "," << Num(r->dissolvedM3, 6) << ","
          << Num(r->volumeAbsDiffM3, 6) << "," << Num(r->volumeRelDiff, 6) << "," << YesNo(r->arch)
          << "," << YesNo(r->archOfReference) << "," << Num(r->frontMaxRelError, 6) << ","
          << Num(r->frontVsReference, 6) << "," << CsvText(r->volumeDiffPerLayer) << ","
          << CsvText(r->device) << "," << CsvText(r->status) << "," << CsvText(r->runDir) << "\n";
    }
    return s.str();
}

std::string FormatMarkdown(const SweepOptions& o, const std::vector<RunResult>& rs,
                           const std::string& device, double elapsed, bool finished) {
    std::ostringstream s;
    s << "# strata_sweep: speed against error\n\n";
    s << "Device: " << device << ". Presets simulated " << Num(o.duration) << " s each; the dam "
      << "break runs to T = 3. " << rs.size() << " runs, " << Num(elapsed, 4) << " s in all"
      << (finished ? "" : " so far (sweep still running)") << ".\n\n";
    s << "Reference of each scene (**ref**): the finest spacing (dam break: largest L/d) with "
         "the smallest CFL number, run with the first solver listed (" +
             o.solvers.front() +
             "). Presets: heightmap RMSE and largest difference on the input grid, eroded "
             "volume per layer (ΔV, m³) and the arch check, against the reference. Dam break: "
             "surge-front error against Martin & Moyce (1952) (the validation's max_rel_error "
             "at T = 0.83, 1.22, 2.00, 2.55) and the largest relative front difference from the "
             "reference over the whole series. wall: the whole run (scene building, simulation, "
             "export); load: the 1-minute load average when the run started. p-steps/s: particles "
             "(all kinds) x steps / step-loop time (presets: steps "
             "2..N; dam break: the whole call). dt: the adaptive step's range; 5 ms is the core's "
             "cap (SphParams::dtMax), where a smaller CFL number changes nothing.\n\n";
    s << "| scene | solver | spacing (m) | CFL | particles | steps | dt (ms) | wall (s) | load | "
         "p-steps/s | height RMSE (m) | max abs (m) | dissolved (m³) | Σ\\|ΔV\\| (m³) | "
         "ΔV rel | arch | front err (exp.) | front Δ vs ref | ΔV per layer (m³) |\n";
    s << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const RunResult* r : TableOrder(o, rs)) {
        const RunSpec& p = r->spec;
        std::string spacing = Num(p.spacing, 3);
        if (p.resolution > 0) spacing += " (L/d " + std::to_string(p.resolution) + ")";
        s << "| " << p.scene << (p.reference ? " **ref**" : "") << " | " << p.solver << " | "
          << spacing << " | " << Num(p.cfl) << " | ";
        if (!r->ok) {
            s << r->status << " | | | | | | | | | | | | | | |\n";
            continue;
        }
        s << r->particles << " | " << r->steps << " | " << Num(1e3 * r->dtMin, 3) << ".."
          << Num(1e3 * r->dtMax, 3) << " | " << Num(r->wallSeconds, 4) << " | " << Num(r->load, 2)
          << " | " << Num(r->particleStepsPerSecond, 3) << " | " << Num(r->heightRmseM, 3) << " | "
          << Num(r->heightMaxAbsM, 3) << " | " << Num(r->dissolvedM3, 4) << " | "
          << Num(r->volumeAbsDiffM3, 3) << " | " << Num(r->volumeRelDiff, 3) << " | "
          << YesNo(r->arch)
          << (r->arch && r->archOfReference && *r->arch != *r->archOfReference
                  ? " (ref " + YesNo(r->archOfReference) + ")"
                  : "")
          << " | " << Num(r->frontMaxRelError, 3) << " | " << Num(r->frontVsReference, 3) << " | "
          << r->volumeDiffPerLayer << " |\n";
    }
    return s.str();
}

/// The 1-minute load average (Linux), NaN elsewhere: wall times on a shared machine need it.
double LoadAverage() {
    std::ifstream f("/proc/loadavg");
    double load = kNaN;
    if (!(f >> load)) return kNaN;
    return load;
}

std::optional<std::string> FindOnPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return std::nullopt;
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const fs::path p = fs::path(dir.empty() ? "." : dir) / program;
        std::error_code ec;
        if (fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0) return p.string();
    }
    return std::nullopt;
}

/// `'text'` for a gnuplot -e string and for the shell around it (no quotes in it).
std::string GnuplotString(const std::string& s) {
    if (s.find_first_of("'\"\\$`") != std::string::npos)
        throw Error(s, "the plot needs a path and labels without quotes, '\\', '$' or '`'");
    return "'" + s + "'";
}

/// Plots DIR/sweep.png with gnuplot; returns what happened, for the user.
std::string Plot(const SweepOptions& o, const std::vector<RunResult>& rs,
                 const std::string& device) {
    const std::optional<std::string> gnuplot = FindOnPath("gnuplot");
    if (!gnuplot) return "plot skipped: gnuplot is not on PATH (sweep.csv and sweep.md written)";
    if (!fs::is_regular_file(o.plotScript))
        return "plot skipped: no plot script at " + o.plotScript + " (give --plot-script)";
    std::vector<std::string> cfls, scenes;
    for (double c : o.cfls) cfls.push_back(Num(c, 6));
    for (const std::string& sc : o.scenes)
        if (std::any_of(rs.begin(), rs.end(),
                        [&](const RunResult& r) { return r.spec.scene == sc && r.ok; }))
            scenes.push_back(sc);
    if (scenes.empty()) return "plot skipped: no run succeeded";
    const std::string png = (fs::path(o.out) / "sweep.png").string();
    AtomicOutput out(png);
    const std::string vars =
        "csv=" + GnuplotString((fs::path(o.out) / "sweep.csv").string()) +
        "; png=" + GnuplotString(out.TempPath()) + "; scenes=" + GnuplotString(Join(scenes, " ")) +
        "; solvers=" + GnuplotString(Join(o.solvers, " ")) +
        "; cfls=" + GnuplotString(Join(cfls, " ")) + "; device=" + GnuplotString(device);
    const std::string log = (fs::path(o.out) / "sweep_plot.log").string();
    const std::string command =
        *gnuplot + " -e \"" + vars + "\" " + GnuplotString(o.plotScript) + " > '" + log + "' 2>&1";
    const int rc = std::system(command.c_str());
    if (rc != 0 || !fs::is_regular_file(out.TempPath()) || fs::file_size(out.TempPath()) == 0)
        return "plot FAILED (gnuplot exit " + std::to_string(rc) + "): see " + log;
    out.Commit();
    return "wrote " + png;
}

/// Removes repeated values, keeping the first of each in place.
template <class T>
void Deduplicate(std::vector<T>& v) {
    std::vector<T> out;
    for (const T& x : v)
        if (std::find(out.begin(), out.end(), x) == out.end()) out.push_back(x);
    v = std::move(out);
}

/// A comma-separated list option (--spacings 0.4,0.3,0.2), its default shown in --help.
template <class T>
CLI::Option* AddListOption(CLI::App& app, const std::string& name, std::vector<T>& values,
                           const std::string& meaning) {
    return app.add_option(name, values, meaning)->delimiter(',')->capture_default_str();
}

int Main(const SweepOptions& o) {
    const std::vector<RunSpec> plan = PlanRuns(o);
    const std::string device = DeviceDescription(ResolveBackend(o.device));
    fs::create_directories(fs::path(o.out) / "runs");
    std::cout << "strata_sweep: " << plan.size() << " runs on " << device << " into " << o.out
              << std::endl;
    std::vector<RunResult> results;
    results.reserve(plan.size());
    const auto start = std::chrono::steady_clock::now();
    auto write = [&](bool finished) {
        const double elapsed = Seconds(start, std::chrono::steady_clock::now());
        WriteFileAtomically((fs::path(o.out) / "sweep.csv").string(), FormatCsv(o, results));
        WriteFileAtomically((fs::path(o.out) / "sweep.md").string(),
                            FormatMarkdown(o, results, device, elapsed, finished));
    };
    int failures = 0;
    for (size_t i = 0; i < plan.size(); ++i) {
        RunResult r;
        r.spec = plan[i];
        r.runDir = (fs::path(o.out) / "runs" / r.spec.id).string();
        std::cout << "[" << i + 1 << "/" << plan.size() << "] " << r.spec.id
                  << (r.spec.reference ? " (reference)" : "") << std::endl;
        r.load = LoadAverage();
        try {
            fs::create_directories(r.runDir);
            if (r.spec.scene == kDamBreak)
                RunDamBreakPoint(o, r);
            else
                RunPreset(o, r);
            r.ok = true;
            r.status = "ok";
        } catch (const std::exception& e) {
            // A run that blows up (a coarse spacing, a large CFL) is a result, not the end.
            r.status = std::string("failed: ") + e.what();
            ++failures;
        }
        // The reference ran first: compare now (the reference with itself: zero errors).
        const RunResult* ref = r.spec.reference ? &r : nullptr;
        for (const RunResult& x : results)
            if (x.spec.scene == r.spec.scene && x.spec.reference) ref = &x;
        if (ref) CompareWithReference(r, *ref);
        std::cout << "    " << r.status;
        if (r.ok) {
            std::cout << ": wall " << Num(r.wallSeconds) << " s, "
                      << Num(r.particleStepsPerSecond, 3) << " particle-steps/s";
            if (r.spec.resolution > 0)
                std::cout << ", front error " << Num(r.frontMaxRelError, 3) << " (vs ref "
                          << Num(r.frontVsReference, 3) << ")";
            else
                std::cout << ", height RMSE " << Num(r.heightRmseM, 3) << " m, arch "
                          << YesNo(r.arch);
        }
        std::cout << std::endl;
        results.push_back(std::move(r));
        // Heightmaps are needed only for the reference; the rest free their grids.
        RunResult& last = results.back();
        if (!last.spec.reference) last.before = last.after = Heightfield{};
        write(false);
    }
    write(true);
    std::string plot;
    try {
        plot = Plot(o, results, device);
    } catch (const std::exception& e) {
        plot = std::string("plot FAILED: ") + e.what();
    }
    if (plot.rfind("plot FAILED", 0) == 0) ++failures;
    std::cout << "wrote " << (fs::path(o.out) / "sweep.csv").string() << " and "
              << (fs::path(o.out) / "sweep.md").string() << "\n"
              << plot << "\n"
              << "total " << Num(Seconds(start, std::chrono::steady_clock::now()), 4) << " s, "
              << failures << " failure(s)" << std::endl;
    return failures == 0 ? kExitOk : kExitFailure;
}

}  // namespace
}  // namespace strata

int main(int argc, char** argv) {
    strata::SweepOptions o;
    CLI::App app{
        "strata_sweep: speed against error. Runs reference scenes over particle spacing, CFL "
        "number and pressure solver, and writes DIR/sweep.csv, DIR/sweep.md and (with gnuplot "
        "on PATH) DIR/sweep.png: error against wall time, log-log."};
    strata::cli::AddDeviceOption(&app, o.device);
    strata::AddListOption(app, "--scenes", o.scenes, "Built-in presets and/or dam-break");
    strata::AddListOption(app, "--spacings", o.spacings, "Particle spacings of the presets (m)");
    strata::AddListOption(app, "--resolutions", o.resolutions,
                          "Dam-break resolutions (particles across the 0.5 m column, L/d)");
    strata::AddListOption(app, "--cfls", o.cfls, "CFL numbers of the adaptive time step");
    strata::AddListOption(app, "--solvers", o.solvers, "Pressure solvers (wcsph, dfsph)");
    app.add_option("--dt-max", o.dtMax,
                   "Largest time step of the preset runs in s (0 = the preset's own, 5 ms: it "
                   "caps both solvers' CFL steps at coarse spacings)");
    app.add_option("--duration", o.duration, "Simulated seconds of each preset run")
        ->capture_default_str();
    app.add_option("--out", o.out, "Output directory")->capture_default_str();
    app.add_option("--plot-script", o.plotScript, "gnuplot script for sweep.png")
        ->capture_default_str();
    app.footer(
        "Reference: in each scene, the finest spacing (dam break: largest L/d) with the smallest\n"
        "CFL number, run with the first solver listed. Every run of the scene is compared with\n"
        "it (heightmap RMSE on the input grid, eroded volume per layer, arch present), so all\n"
        "solvers are measured against one common answer; the dam break is also compared with\n"
        "the experiment (front max_rel_error, Martin & Moyce 1952). The presets cap the step at\n"
        "sim.dt_max = 5 ms: there a CFL number matters only where cfl * 2 d / (c0 + v) < 5 ms\n"
        "(c0 = 30 m/s: d < 0.2 m at CFL 0.4); lift the cap with --dt-max. The dt columns show it.\n"
        "Wall times are only comparable between runs on equally loaded cores.\n\n"
        "The defaults: 2 presets x 3 spacings x 2 CFL numbers x 2 solvers, 6 s simulated, and\n"
        "the dam break at L/d 12, 16, 20. The measured CPU sweep (36 runs, 379 s on 2 cores):\n"
        "  strata_sweep --device cpu --cfls 0.4,0.2 --dt-max 0.02 --out out/sweep-cpu\n"
        "A finer grid for one GPU (H100), the coastal-arch preset's full 16 s:\n"
        "  strata_sweep --device cuda --spacings 0.4,0.3,0.2,0.15 --cfls 0.4,0.2,0.1 \\\n"
        "    --resolutions 20,40,80,120 --duration 16 --out out/sweep-gpu\n"
        "(where one call has a time limit, run it per scene: --scenes coastal-arch, ...).");
    CLI11_PARSE(app, argc, argv);
    strata::Deduplicate(o.scenes);  // a value given twice would run twice into one directory
    strata::Deduplicate(o.spacings);
    strata::Deduplicate(o.resolutions);
    strata::Deduplicate(o.cfls);
    strata::Deduplicate(o.solvers);
    return strata::ExitStatusOf("strata_sweep", [&] { return strata::Main(o); });
}

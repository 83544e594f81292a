// `dam-break`: a water column L wide and 2L high, released at hydrostatic rest, collapses; the
// surge front Z = x/L against T = t sqrt(2g/L) is compared with Martin & Moyce (1952),
// digitised from their Fig. 3, allowing for their gate's release delay.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cuda/simulation.h"
#include "src/common/csv_file.h"
#include "src/scene/hydrostatic_start.h"
#include "src/scene/lattice.h"
#include "src/validation/dam_break_scene.h"
#include "src/validation/validation.h"

namespace strata {

namespace {
/// Martin & Moyce (1952) Fig. 3, n^2 = 2, the a = 2.25 in column (PySPH's db_exp_data.py,
/// mm_data_2; the published table has two more points past T = 3, where this run stops).
constexpr double kExperimentT[] = {0.832, 1.219, 1.997, 2.547};
constexpr double kExperimentZ[] = {1.217, 1.474, 2.292, 2.995};
/// The experiment's release delay t0 (T units): the simulation is compared as Z_sim(T - t0).
/// Martin & Moyce held the column behind a gate and counted t from the start of its removal;
/// the gate took time to clear, so their column began to move later than the instantaneous
/// release simulated here. The simulated front leads theirs by a delay, not a speed: without
/// the offset it is 10-17 % ahead at every resolution, while from T = 2 to 2.55 both advance at
/// dZ/dT = 1.3. One value for every resolution, fitted once: least squares of the relative
/// errors at the four points for L/d = 20, 40 and 60 together, constrained to 0 <= t0 <= 0.3.
/// Refitted with the solid-share hydrostatic start (session 11, CUDA on an H100, front series of
/// `strata validate dam-break --csv` at L/d 20-120): 0.250 (each resolution alone 0.256, 0.247,
/// 0.245; 80, 100 and 120 alone 0.245, 0.245, 0.243; all six together 0.247; the earlier start
/// gave 0.241). 0.25 in T is 13.5 ms for their a = 2.25 in column, 40 ms for L = 0.5 m here.
constexpr double kGateOffset = 0.25;
/// The water's Reynolds number sqrt(g L) L / nu, fixed for every resolution. Water's own
/// (4e4 in the experiment) would need a boundary layer far thinner than any spacing affordable
/// here; at 3000 the floor's layer, L / sqrt(Re) = 9 mm, is about one spacing at L/d = 60,
/// and the front is set by inertia and gravity (it moves 0.6 % at most from L/d = 40 to 60).
constexpr float kReynolds = 3000.0f;
/// Monaghan's alpha: the least that keeps the front's tip together (measured at L/d = 20, the
/// coarsest). With alpha = 0 and 0.005 single particles shoot ahead at 14.7 and 10.2 m/s (3.3
/// and 2.3 x the fall speed sqrt(2 g 2L)) and the front runs at dZ/dT = 1.45 from T = 2 to
/// 2.55 against the experiment's 1.28; 0.01 holds the fastest to 5.5 m/s and the front to 1.29.
constexpr float kAlpha = 0.01f;

double Interpolate(const std::vector<std::vector<double>>& series, double t) {
    for (size_t i = 1; i < series.size(); ++i) {
        if (series[i][0] >= t) {
            const double t0 = series[i - 1][0], t1 = series[i][0];
            const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
            return series[i - 1][1] * (1 - w) + series[i][1] * w;
        }
    }
    return series.empty() ? 0.0 : series.back()[1];
}

constexpr float kL = 0.5f;   ///< m: the column is L wide and 2L high
constexpr float kG = 9.81f;  ///< m/s^2

/// The water's viscosity and the time step's settings.
void SetDamBreakWater(SimulationConfig& config, const ValidationOptions& options) {
    const float L = kL, g = kG;
    // nu = sqrt(g L) L / Re = 3.7e-4 m^2/s at L = 0.5 m. The artificial viscosity adds
    // alpha h c0 / 10 = 2.2e-3, 1.1e-3 and 7.4e-4 m^2/s at L/d = 20, 40 and 60: it dominates
    // the coarse runs and fades with the spacing.
    config.sph.viscosity = std::sqrt(g * L) * L / kReynolds;
    config.sph.viscosityAlpha = kAlpha;
    // No-slip floor, as in the experiment, with the water's own viscosity (Morris 1997).
    config.sph.wallViscosity = config.sph.viscosity;
    if (options.cfl > 0.0f) config.sph.cflNumber = options.cfl;
    config.sph.solver = options.solver;
}

/// T = t sqrt(2 g / L).
double TimeScale() { return std::sqrt(2.0 * kG / kL); }

/// Runs to T = 3, recording the surge front (T, Z = x / L) every 0.02 in T; d: the spacing.
std::vector<std::vector<double>> TrackFront(Simulation& sim, float d) {
    const float L = kL;
    const double timeScale = TimeScale();  // T = t * timeScale
    const double tEnd = 3.0 / timeScale;
    std::vector<std::vector<double>> series;
    double nextSample = 0.0;
    auto sample = [&](const Simulation& s) {
        if (s.time() + 1e-9 < nextSample) return true;
        const HostParticles snap = s.Snapshot();
        float front = 0.0f;
        for (size_t i = 0; i < snap.size(); ++i)
            if (KindOf(snap.pos[i]) == int(ParticleKind::Fluid))
                front = std::max(front, snap.pos[i].x + 0.5f * d);
        series.push_back({s.time() * timeScale, front / L});
        nextSample += 0.02 / timeScale;
        return true;
    };
    sample(sim);
    sim.AdvanceTo(tEnd, sample);
    return series;
}

/// The front's fastest dx/dt = sqrt(2 g L) dZ/dT over windows of 0.2 in T (m/s).
double FrontSpeed(const std::vector<std::vector<double>>& series) {
    const float L = kL, g = kG;
    double frontSpeed = 0.0;
    for (double a = 0.0; a + 0.2 <= 3.0; a += 0.02)
        frontSpeed = std::max(frontSpeed, (Interpolate(series, a + 0.2) - Interpolate(series, a)) /
                                              0.2 * std::sqrt(2.0 * g * L));
    return frontSpeed;
}

/// The front against Martin & Moyce at their four times: the table, verdict and figures.
ValidationResult JudgeDamBreak(const Simulation& sim, const SimulationConfig& config,
                               const std::vector<std::vector<double>>& series, int res,
                               const ValidationOptions& options) {
    ValidationResult r;
    r.name = "dam-break";
    std::ostringstream t;
    t << "dam-break: " << sim.fluidCount() << " fluid + " << sim.solidCount()
      << " wall particles, L/d = " << res << ", " << sim.stats().steps << " steps, dt "
      << sim.stats().dtMin << ".." << sim.stats().dtMax << " s, "
      << PressureSolverName(config.sph.solver) << SolverIterations(sim.stats()) << ", device "
      << DeviceDescription(options.backend) << "\n";
    // Mach numbers: of the fastest particle (a splash at the front's tip) and of the front.
    const double c0 = config.sph.soundSpeed, mach = sim.stats().maxSpeed / c0;
    const double frontSpeed = FrontSpeed(series);
    t << "  c0 = " << c0 << " m/s; fastest particle " << sim.stats().maxSpeed << " m/s (Mach "
      << mach << "), front " << frontSpeed << " m/s (Mach " << frontSpeed / c0
      << "); gate offset t0 = " << kGateOffset << " (T units)\n";
    t << "  T      Z_exp   Z_sim(T)  rel_error  Z_sim(T-t0)  rel_error\n";
    double worst = 0.0, worstUnshifted = 0.0;
    t.precision(4);
    for (size_t k = 0; k < std::size(kExperimentT); ++k) {
        const double raw = Interpolate(series, kExperimentT[k]);
        const double z = Interpolate(series, kExperimentT[k] - kGateOffset);
        const double rawErr = std::fabs(raw - kExperimentZ[k]) / kExperimentZ[k];
        const double err = std::fabs(z - kExperimentZ[k]) / kExperimentZ[k];
        worst = std::max(worst, err);
        worstUnshifted = std::max(worstUnshifted, rawErr);
        t << "  " << kExperimentT[k] << "  " << kExperimentZ[k] << "  " << raw << "  " << rawErr
          << "  " << z << "  " << err << "\n";
    }
    t << "  max rel_error " << worstUnshifted << " without the offset, " << worst << " with it\n";
    r.table = t.str();
    r.metric = "max_rel_error";
    r.value = worst;
    r.target = "<=0.10";
    r.pass = worst <= 0.10;
    r.figures = {{"max_rel_error", worst},
                 {"max_rel_error_without_offset", worstUnshifted},
                 {"peak_mach", mach},
                 {"front_mach", frontSpeed / c0},
                 {"gate_offset", kGateOffset},
                 {"particles", double(sim.fluidCount() + sim.solidCount())},
                 {"steps", double(sim.stats().steps)},
                 {"dt_min", sim.stats().dtMin},
                 {"dt_max", sim.stats().dtMax}};
    if (!options.csvPath.empty()) WriteCsv(options.csvPath, "T,Z", series);
    return r;
}
}  // namespace

DamBreakScene MakeDamBreakScene(float L, int res, float tankLength, Backend backend) {
    const float g = 9.81f, d = L / float(res);
    const float thickness = 8.0f * d;  // quasi-2-D: periodic in y
    const Box column{{0, 0, 0}, {L, thickness, 2.0f * L}};
    const Box domain{{0, 0, 0}, {tankLength, thickness, 3.0f * L}};
    DamBreakScene s;
    s.config.backend = backend;
    s.config.sph = MakeSphParams(d, std::sqrt(2.0f * g * 2.0f * L), domain);
    s.config.sph.periodicY = true;
    AddLattice(s.particles, column, d, ParticleKind::Fluid);
    WallFaces faces;
    faces.yLo = faces.yHi = false;
    AddBoxWalls(s.particles, domain, d, 2, faces);
    // At rest under its own weight (Tait), not at rho0 with p = 0 free-falling onto the floor.
    CompressToHydrostaticRest(s.particles, s.config.sph, column.hi.z, d);
    s.config.dissolution.enabled = false;
    return s;
}

ValidationResult RunDamBreak(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 40;
    DamBreakScene scene = MakeDamBreakScene(kL, res, 5.0f * kL, options.backend);
    SetDamBreakWater(scene.config, options);
    Simulation sim(scene.config, scene.particles);
    const std::vector<std::vector<double>> series = TrackFront(sim, kL / float(res));
    return JudgeDamBreak(sim, scene.config, series, res, options);
}

}  // namespace strata

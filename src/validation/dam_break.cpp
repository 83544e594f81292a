// `dam-break`: a water column L wide and 2L high collapses; the surge front Z = x/L against
// T = t sqrt(2g/L) is compared with Martin & Moyce (1952), digitised from their Fig. 3.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cuda/simulation.h"
#include "src/scene/lattice.h"
#include "src/validation/dam_break_scene.h"
#include "src/validation/validation.h"

namespace strata {

namespace {
/// Martin & Moyce (1952) Fig. 3, n^2 = 2 (as carried in PySPH's db_exp_data.py), T <= 3.
constexpr double kExperimentT[] = {0.832, 1.219, 1.997, 2.547};
constexpr double kExperimentZ[] = {1.217, 1.474, 2.292, 2.995};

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
}  // namespace

DamBreakScene MakeDamBreakScene(float L, int res, float tankLength, Backend backend) {
    const float g = 9.81f, d = L / float(res);
    const float thickness = 8.0f * d;  // quasi-2-D: periodic in y
    const Box column{{0, 0, 0}, {L, thickness, 2.0f * L}};
    const Box domain{{0, 0, 0}, {tankLength, thickness, 3.0f * L}};
    DamBreakScene s;
    AddLattice(s.particles, column, d, ParticleKind::Fluid);
    WallFaces faces;
    faces.yLo = faces.yHi = false;
    AddBoxWalls(s.particles, domain, d, 2, faces);
    s.config.backend = backend;
    s.config.sph = MakeSphParams(d, std::sqrt(2.0f * g * 2.0f * L), domain);
    s.config.sph.periodicY = true;
    s.config.dissolution.enabled = false;
    return s;
}

ValidationResult RunDamBreak(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 40;
    const float L = 0.5f, g = 9.81f;
    const float d = L / float(res);
    DamBreakScene scene = MakeDamBreakScene(L, res, 5.0f * L, options.backend);
    const HostParticles& particles = scene.particles;
    SimulationConfig& config = scene.config;
    config.sph.viscosityAlpha = 0.02f;
    // No-slip tank floor, as in the experiment: a wall viscosity fixed in m^2/s (the value
    // alpha_b = 0.1 gives at L/d = 20), so refining the particles does not thin the friction.
    config.sph.wallViscosity = 0.1f * (2.0f * L / 20.0f) * config.sph.soundSpeed * 0.125f;
    if (options.cfl > 0.0f) config.sph.cflNumber = options.cfl;
    config.sph.solver = options.solver;
    Simulation sim(config, particles);

    const double timeScale = std::sqrt(2.0 * g / L);  // T = t * timeScale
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

    ValidationResult r;
    r.name = "dam-break";
    std::ostringstream t;
    t << "dam-break: " << sim.fluidCount() << " fluid + " << sim.solidCount()
      << " wall particles, L/d = " << res << ", " << sim.stats().steps << " steps, dt "
      << sim.stats().dtMin << ".." << sim.stats().dtMax << " s, "
      << PressureSolverName(config.sph.solver) << SolverIterations(sim.stats()) << ", device "
      << DeviceDescription(options.backend) << "\n";
    t << "  T      Z_exp   Z_sim   rel_error\n";
    double worst = 0.0;
    t.precision(4);
    for (size_t k = 0; k < std::size(kExperimentT); ++k) {
        const double z = Interpolate(series, kExperimentT[k]);
        const double err = std::fabs(z - kExperimentZ[k]) / kExperimentZ[k];
        worst = std::max(worst, err);
        t << "  " << kExperimentT[k] << "  " << kExperimentZ[k] << "  " << z << "  " << err << "\n";
    }
    r.table = t.str();
    r.metric = "max_rel_error";
    r.value = worst;
    r.target = "<=0.10";
    r.pass = worst <= 0.10;
    if (!options.csvPath.empty()) WriteCsv(options.csvPath, "T,Z", series);
    return r;
}

}  // namespace strata

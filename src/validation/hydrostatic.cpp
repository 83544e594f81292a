// `hydrostatic`: water settles in a walled tank; density error and pressure against rho g d.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cuda/simulation.h"
#include "src/common/csv_file.h"
#include "src/validation/still_tank_scene.h"
#include "src/validation/validation.h"

namespace strata {

namespace {
constexpr float kWallViscosity = 0.05f;          ///< nu_b (m^2/s) of the tank's walls
constexpr float kDepth = 1.0f, kWidth = 1.0f;    ///< m: a cube of water
constexpr double kSettle = 3.0, kAverage = 0.5;  ///< s: run time, averaged over the last

/// Where the tank is measured: the interior, and three depths below the free surface.
struct Probe {
    float d = 0.0f;  ///< m: the spacing
    float h = 0.0f;  ///< m: the support radius
    float rho0 = 0.0f;
    float checkDepths[3] = {0.25f * kDepth, 0.5f * kDepth, 0.75f * kDepth};
};

/// Sums over every step of the averaging window.
struct SettledSums {
    int samples = 0;
    double pressureSum[3] = {0, 0, 0}, pressureCount[3] = {0, 0, 0};
    double densityErrSum = 0.0, densityCount = 0.0, surfaceSum = 0.0;
};

/// The free surface: the highest interior fluid particle plus half a spacing.
float FreeSurface(const HostParticles& snap, const Probe& probe) {
    const float h = probe.h;
    float top = 0.0f;
    for (size_t i = 0; i < snap.size(); ++i) {
        const Vec4 x = snap.pos[i];
        if (KindOf(x) == int(ParticleKind::Fluid) && x.x > h && x.x < kWidth - h && x.y > h &&
            x.y < kWidth - h)
            top = std::max(top, x.z + 0.5f * probe.d);
    }
    return top;
}

/// One step's snapshot into the sums: its free surface, interior density error and the
/// pressure at the check depths.
void AddSnapshot(const HostParticles& snap, const Probe& probe, SettledSums& sums) {
    const float h = probe.h, rho0 = probe.rho0, d = probe.d;
    const float top = FreeSurface(snap, probe);
    sums.surfaceSum += top;
    for (size_t i = 0; i < snap.size(); ++i) {
        if (KindOf(snap.pos[i]) != int(ParticleKind::Fluid)) continue;
        const Vec4 x = snap.pos[i];
        // Interior only: the kernel is truncated within h of the free surface and walls.
        if (x.x < h || x.x > kWidth - h || x.y < h || x.y > kWidth - h) continue;
        const float rho = snap.density[i];
        const float p = snap.pressure[i];  // from the solver: Tait (WCSPH) or the solves
        if (x.z < top - h && x.z > h) {
            sums.densityErrSum += std::fabs(rho - rho0) / rho0;
            sums.densityCount += 1;
        }
        for (int k = 0; k < 3; ++k) {
            if (std::fabs((top - x.z) - probe.checkDepths[k]) <= 0.5f * d) {
                sums.pressureSum[k] += p;
                sums.pressureCount[k] += 1;
            }
        }
    }
}

/// Settle, then average over every step of the last `kAverage` seconds: DFSPH's pressure (its
/// solves' k sums) alternates from step to step, and a few snapshots alias with it (5 of them
/// read 0.34-2.2 x rho g d where the mean over every step is within 1-5 % at 16-24).
SettledSums SettleAndAverage(Simulation& sim, const Probe& probe) {
    sim.AdvanceTo(kSettle - kAverage);
    SettledSums sums;
    while (sim.time() < kSettle) {
        sim.Step(kSettle);
        ++sums.samples;
        AddSnapshot(sim.Snapshot(), probe, sums);
    }
    return sums;
}

/// The table, the verdict and the CSV of the pressures against rho g d.
ValidationResult JudgeHydrostatic(const Simulation& sim, const SimulationConfig& config,
                                  const Probe& probe, const SettledSums& sums,
                                  const ValidationOptions& options) {
    const float rho0 = probe.rho0, g = 9.81f;
    const float* checkDepths = probe.checkDepths;
    ValidationResult r;
    r.name = "hydrostatic";
    const double densityErr = sums.densityCount > 0 ? sums.densityErrSum / sums.densityCount : 1.0;
    std::ostringstream t;
    t << "hydrostatic: " << sim.fluidCount() << " fluid + " << sim.solidCount()
      << " wall particles, spacing " << probe.d << " m, " << sim.stats().steps << " steps, dt "
      << sim.stats().dtMin << ".." << sim.stats().dtMax << " s, "
      << PressureSolverName(config.sph.solver) << SolverIterations(sim.stats()) << ", device "
      << DeviceDescription(options.backend) << "\n";
    t << "  depth_m  p_sim_Pa  p_ref_Pa  rel_error\n";
    double worst = 0.0;
    std::vector<std::vector<double>> rows;
    for (int k = 0; k < 3; ++k) {
        const double ref = rho0 * g * checkDepths[k];
        const double sim_p =
            sums.pressureCount[k] > 0 ? sums.pressureSum[k] / sums.pressureCount[k] : 0.0;
        const double err = std::fabs(sim_p - ref) / ref;
        worst = std::max(worst, err);
        rows.push_back({checkDepths[k], sim_p, ref});
        t.precision(4);
        t << "  " << checkDepths[k] << "  " << sim_p << "  " << ref << "  " << err << "\n";
    }
    t << "  free surface at z = " << sums.surfaceSum / sums.samples << " m (filled to " << kDepth
      << " m); depth is measured from it; pressure and density are means over the " << sums.samples
      << " steps of the last " << kAverage << " s\n";
    t << "  mean interior density error " << densityErr << " (target < 0.01)\n";
    r.table = t.str();
    r.metric = "pressure_error";
    r.value = worst;
    r.target = "<=0.05 and density_error<0.01";
    r.pass = worst <= 0.05 && densityErr < 0.01;
    r.figures = {{"pressure_error", worst}, {"density_error", densityErr}};
    if (!options.csvPath.empty()) WriteCsv(options.csvPath, "depth,p_sim,p_ref", rows);
    return r;
}
}  // namespace

ValidationResult RunHydrostatic(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 16;
    StillTankScene scene = MakeStillTankScene(kDepth, res, options.cfl, options.backend);
    SimulationConfig& config = scene.config;
    config.sph.viscosityAlpha = 0.1f;  // damps the settling oscillation; a static test
    // No-slip walls, nu_b fixed in m^2/s (Morris 1997): at rest they only damp the residual
    // sloshing along the walls, which without friction lifts the surface particles that the
    // free surface (and so every depth) is measured from by 1-2 cm at L/d = 16-20 (pressure
    // errors 6-9 % at 0.25 m; 3.0 and 3.3 % at L/d = 16 and 20 with this friction).
    config.sph.wallViscosity = kWallViscosity;
    config.sph.solver = options.solver;
    Simulation sim(config, scene.particles);

    Probe probe;
    probe.d = kDepth / float(res);
    probe.h = config.sph.supportRadius;
    probe.rho0 = config.sph.restDensity;
    const SettledSums sums = SettleAndAverage(sim, probe);
    return JudgeHydrostatic(sim, config, probe, sums, options);
}

}  // namespace strata

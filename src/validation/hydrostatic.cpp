// `hydrostatic`: water settles in a walled tank; density error and pressure against rho g d.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cuda/simulation.h"
#include "src/validation/still_tank_scene.h"
#include "src/validation/validation.h"

namespace strata {

namespace {
constexpr float kWallViscosity = 0.05f;  ///< nu_b (m^2/s) of the tank's walls
}  // namespace

ValidationResult RunHydrostatic(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 16;
    const float depth = 1.0f, width = 1.0f;  // a cube of water
    const float d = depth / float(res);
    StillTankScene scene = MakeStillTankScene(depth, res, options.cfl, options.backend);
    SimulationConfig& config = scene.config;
    config.sph.viscosityAlpha = 0.1f;  // damps the settling oscillation; a static test
    // No-slip walls, nu_b fixed in m^2/s (Morris 1997): at rest they only damp the residual
    // sloshing along the walls, which without friction lifts the surface particles that the
    // free surface (and so every depth) is measured from by 1-2 cm at L/d = 16-20 (pressure
    // errors 6-9 % at 0.25 m; 3.0 and 3.3 % at L/d = 16 and 20 with this friction).
    config.sph.wallViscosity = kWallViscosity;
    config.sph.solver = options.solver;
    Simulation sim(config, scene.particles);

    // Settle, then average over every step of the last `average` seconds: DFSPH's pressure (its
    // solves' k sums) alternates from step to step, and a few snapshots alias with it (5 of them
    // read 0.34-2.2 x rho g d where the mean over every step is within 1-5 % at 16-24).
    const double settle = 3.0, average = 0.5;
    sim.AdvanceTo(settle - average);
    int samples = 0;
    const float h = config.sph.supportRadius;
    const float rho0 = config.sph.restDensity, g = 9.81f;
    const float checkDepths[3] = {0.25f * depth, 0.5f * depth, 0.75f * depth};
    double pressureSum[3] = {0, 0, 0}, pressureCount[3] = {0, 0, 0};
    double densityErrSum = 0.0, densityCount = 0.0, surfaceSum = 0.0;
    while (sim.time() < settle) {
        sim.Step(settle);
        ++samples;
        const HostParticles snap = sim.Snapshot();
        // The free surface: the highest interior fluid particle plus half a spacing.
        float top = 0.0f;
        for (size_t i = 0; i < snap.size(); ++i) {
            const Vec4 x = snap.pos[i];
            if (KindOf(x) == int(ParticleKind::Fluid) && x.x > h && x.x < width - h && x.y > h &&
                x.y < width - h)
                top = std::max(top, x.z + 0.5f * d);
        }
        surfaceSum += top;
        for (size_t i = 0; i < snap.size(); ++i) {
            if (KindOf(snap.pos[i]) != int(ParticleKind::Fluid)) continue;
            const Vec4 x = snap.pos[i];
            // Interior only: the kernel is truncated within h of the free surface and walls.
            if (x.x < h || x.x > width - h || x.y < h || x.y > width - h) continue;
            const float rho = snap.density[i];
            const float p = snap.pressure[i];  // from the solver: Tait (WCSPH) or the solves
            if (x.z < top - h && x.z > h) {
                densityErrSum += std::fabs(rho - rho0) / rho0;
                densityCount += 1;
            }
            for (int k = 0; k < 3; ++k) {
                if (std::fabs((top - x.z) - checkDepths[k]) <= 0.5f * d) {
                    pressureSum[k] += p;
                    pressureCount[k] += 1;
                }
            }
        }
    }
    ValidationResult r;
    r.name = "hydrostatic";
    const double densityErr = densityCount > 0 ? densityErrSum / densityCount : 1.0;
    std::ostringstream t;
    t << "hydrostatic: " << sim.fluidCount() << " fluid + " << sim.solidCount()
      << " wall particles, spacing " << d << " m, " << sim.stats().steps << " steps, dt "
      << sim.stats().dtMin << ".." << sim.stats().dtMax << " s, "
      << PressureSolverName(config.sph.solver) << SolverIterations(sim.stats()) << ", device "
      << DeviceDescription(options.backend) << "\n";
    t << "  depth_m  p_sim_Pa  p_ref_Pa  rel_error\n";
    double worst = 0.0;
    std::vector<std::vector<double>> rows;
    for (int k = 0; k < 3; ++k) {
        const double ref = rho0 * g * checkDepths[k];
        const double sim_p = pressureCount[k] > 0 ? pressureSum[k] / pressureCount[k] : 0.0;
        const double err = std::fabs(sim_p - ref) / ref;
        worst = std::max(worst, err);
        rows.push_back({checkDepths[k], sim_p, ref});
        t.precision(4);
        t << "  " << checkDepths[k] << "  " << sim_p << "  " << ref << "  " << err << "\n";
    }
    t << "  free surface at z = " << surfaceSum / samples << " m (filled to " << depth
      << " m); depth is measured from it; pressure and density are means over the " << samples
      << " steps of the last " << average << " s\n";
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

}  // namespace strata

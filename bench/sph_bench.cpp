// strata_bench: ms per step, particle-steps per second and neighbours per particle of the SPH +
// dissolution core at about 100k, 430k, 1M and 4M particles, with the device that ran them.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "cuda/simulation.h"
#include "src/cli/option_checks.h"
#include "src/common/error.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

/// A sloshing tank (periodic in x and y, floor below) with a dissolving rock block: every pass
/// of the step runs. Spacing is chosen so that the scene holds about `target` particles.
struct BenchScene {
    HostParticles particles;
    SimulationConfig config;
};

BenchScene MakeScene(size_t target, Backend backend, PressureSolver solver) {
    // Domain 2 x 1 x 1 (m) scaled; water 0.5 deep, rock block 0.3 x 0.3 x 0.4, floor 2 layers.
    const double volume = 2.0 * 1.0 * (0.5 + 0.0);  // water dominates the count
    const float d = float(std::cbrt(volume / double(target)) * 0.97);
    const Box domain{{0, 0, 0}, {2.0f, 1.0f, 1.0f}};
    BenchScene s;
    const Box block{{0.85f, 0.35f, 0.0f}, {1.15f, 0.65f, 0.4f}};
    AddLattice(s.particles, Box{{0, 0, 0}, {2.0f, 1.0f, 0.5f}}, d, ParticleKind::Fluid, -1, 0,
               [&](Vec3 x) { return !block.Contains(x); });
    AddLattice(s.particles, block, d, ParticleKind::Solute, 0, 50.0f);
    WallFaces floorOnly;
    floorOnly.xLo = floorOnly.xHi = floorOnly.yLo = floorOnly.yHi = false;
    AddBoxWalls(s.particles, domain, d, 2, floorOnly);
    s.config.backend = backend;
    s.config.sph = MakeSphParams(d, 2.0f, domain);
    s.config.sph.periodicX = s.config.sph.periodicY = true;
    s.config.sph.solver = solver;
    s.config.dissolution.soluteSpacing = d;
    s.config.forces.waves.enabled = true;
    s.config.forces.waves.region = domain;
    s.config.forces.waves.amplitude = 2.0f;
    s.config.forces.waves.period = 1.0f;
    return s;
}

struct Row {
    size_t particles;
    double msPerStep, particleStepsPerSecond, neighbours, dt;
    double simSecondsPerSecond;  ///< simulated time per wall second: what a larger dt buys
    double iterationsPerStep;    ///< DFSPH density + divergence solve iterations (0 for WCSPH)
};

Row Measure(size_t target, Backend backend, int steps, PressureSolver solver) {
    BenchScene scene = MakeScene(target, backend, solver);
    Simulation sim(scene.config, scene.particles);
    for (int i = 0; i < 10; ++i) sim.Step();  // warm-up: allocation, first sort, caches
    const double simStart = sim.time();
    const long itStart = sim.stats().densityIterations + sim.stats().divergenceIterations;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) sim.Step();  // Step reads the step's maxima back: synchronised
    const auto t1 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    const std::vector<int> counts = sim.NeighbourCounts();
    double sum = 0.0, n = 0.0;
    for (int c : counts)
        if (c >= 0) sum += c, n += 1;
    const size_t count = scene.particles.size();
    const long its = sim.stats().densityIterations + sim.stats().divergenceIterations - itStart;
    return {count,
            1e3 * seconds / steps,
            double(count) * steps / seconds,
            sum / n,
            sim.stats().lastDt,
            (sim.time() - simStart) / seconds,
            double(its) / steps};
}

}  // namespace
}  // namespace strata

int main(int argc, char** argv) {
    CLI::App app{"strata SPH core benchmark"};
    std::string device = "auto";
    std::vector<double> sizes{1e5, 4.3e5, 1e6, 4e6};
    int steps = 50;
    std::string solver = "wcsph";
    strata::cli::AddDeviceOption(&app, device);
    app.add_option("--sizes", sizes, "Approximate particle counts")->capture_default_str();
    app.add_option("--steps", steps, "Timed steps per size")->capture_default_str();
    app.add_option("--solver", solver, "Pressure solver: wcsph|dfsph")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    try {
        const strata::Backend backend = strata::ResolveBackend(device);
        const strata::PressureSolver ps = strata::ParsePressureSolver(solver, "--solver");
        std::printf("device: %s, solver %s\n", strata::DeviceDescription(backend).c_str(),
                    strata::PressureSolverName(ps));
        std::printf("%10s %10s %14s %10s %10s %10s %8s\n", "particles", "ms/step", "p-steps/s",
                    "neighbours", "dt_s", "sim_s/s", "iter");
        for (double s : sizes) {
            const strata::Row r = strata::Measure(size_t(s), backend, steps, ps);
            std::printf("%10zu %10.3f %14.4g %10.1f %10.3g %10.4g %8.2f\n", r.particles,
                        r.msPerStep, r.particleStepsPerSecond, r.neighbours, r.dt,
                        r.simSecondsPerSecond, r.iterationsPerStep);
            std::fflush(stdout);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "strata_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}

// strata_components_bench: time to label the rock's connected components (Simulation::LabelRock,
// cuda/rock_components.h) on about 1M rock particles, with the machine, threads and load.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "cuda/simulation.h"
#include "src/cli/option_checks.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

/// A cube of rock lattice sites, each rock with probability `density`, the bottom layer fixed
/// rock: about `target` rock particles at spacing 0.1 m (the rock and fluid lattices alike, so
/// the neighbour grid's cells are 2 rock spacings wide, as in an erode scene).
struct Field {
    HostParticles particles;
    SimulationConfig config;
};

Field MakeField(size_t target, double density, Backend backend, uint32_t seed) {
    const float d = 0.1f;
    const int n = int(std::ceil(std::cbrt(double(target) / density)));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Field f;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                if (u(rng) >= density) continue;
                f.particles.Add({(i + 0.5f) * d, (j + 0.5f) * d, (k + 0.5f) * d},
                                ParticleKind::Solute, 0, k == 0 ? kFixedRockActivation : 1.0f);
            }
    f.config.backend = backend;
    f.config.sph = MakeSphParams(d, 1.0f, {{0, 0, 0}, {n * d, n * d, n * d}});
    f.config.dissolution.soluteSpacing = d;
    return f;
}

std::string CpuModel() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

std::string LoadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace
}  // namespace strata

int main(int argc, char** argv) {
    CLI::App app{"strata rock components benchmark"};
    std::string device = "cpu";
    double target = 1e6;
    std::vector<double> densities{0.75, 0.3116};
    int repeats = 7;
    strata::cli::AddDeviceOption(&app, device);
    app.add_option("--particles", target, "Rock particles (approximate)")->capture_default_str();
    app.add_option("--densities", densities, "Rock occupancy of the lattice (0.3116: percolation)")
        ->capture_default_str();
    app.add_option("--repeats", repeats, "Timed labellings per density")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    try {
        using namespace strata;
        const Backend backend = ResolveBackend(device);
        std::printf("device: %s; CPU %s, %d OpenMP threads; load average %s\n",
                    DeviceDescription(backend).c_str(), CpuModel().c_str(), CpuThreadCount(),
                    LoadAverage().c_str());
        std::printf("%8s %10s %8s %12s %14s %10s %10s\n", "density", "rock", "bodies", "body_parts",
                    "first_ms(+sort)", "median_ms", "min_ms");
        for (double density : densities) {
            const Field f = MakeField(size_t(target), density, backend, 1);
            Simulation sim(f.config, f.particles);
            auto t0 = std::chrono::steady_clock::now();
            const RockComponentCounts c = sim.LabelRock();  // sorts the fresh engine first
            const double first = Seconds(t0);
            std::vector<double> times;
            for (int r = 0; r < repeats; ++r) {
                t0 = std::chrono::steady_clock::now();
                sim.LabelRock();  // reads the counts back: synchronised
                times.push_back(Seconds(t0));
            }
            std::sort(times.begin(), times.end());
            std::printf("%8.4f %10zu %8d %12d %14.1f %10.1f %10.1f\n", density, f.particles.size(),
                        c.bodies, c.bodyParticles, 1e3 * first, 1e3 * times[times.size() / 2],
                        1e3 * times.front());
            std::fflush(stdout);
        }
        std::printf("load average after: %s\n", LoadAverage().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "strata_components_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}

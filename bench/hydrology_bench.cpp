// strata_hydrology_bench: the time of each hydrology step (sea mask, Priority-Flood filling,
// D8 directions, accumulation, channel network, main river) on the shared real DEMs and on a
// synthetic fractal terrain, with the peak resident memory. Single-threaded host code.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "src/common/error.h"
#include "src/hydro/hydrology.h"
#ifdef STRATA_HYDRO_BENCH_GDAL
#include "src/terrain/gdal_heightfield.h"
#endif

namespace strata {
namespace {

using Clock = std::chrono::steady_clock;

double PeakResidentMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

/// Value noise: octaves of bilinearly interpolated random lattices (relief ~ 500 m over the
/// grid, finest octave at 4 cells), plus 0.5 m of white noise for pits everywhere.
Heightfield FractalTerrain(int size, double cell, uint32_t seed) {
    Heightfield hf;
    hf.width = hf.height = size;
    hf.cellSizeX = hf.cellSizeY = cell;
    hf.z.assign(hf.CellCount(), 0.0f);
    hf.valid.assign(hf.CellCount(), 1);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    double amplitude = 250.0;
    for (int period = size / 2; period >= 4; period /= 2, amplitude *= 0.5) {
        const int n = size / period + 2;
        std::vector<float> lattice(size_t(n) * n);
        for (float& v : lattice) v = u(rng);
        for (int row = 0; row < size; ++row) {
            const double fy = double(row) / period;
            const int j = int(fy);
            const float ty = float(fy - j);
            for (int col = 0; col < size; ++col) {
                const double fx = double(col) / period;
                const int i = int(fx);
                const float tx = float(fx - i);
                const float a = lattice[size_t(j) * n + i], b = lattice[size_t(j) * n + i + 1];
                const float c = lattice[size_t(j + 1) * n + i],
                            d = lattice[size_t(j + 1) * n + i + 1];
                hf.z[hf.Index(col, row)] += float(amplitude * ((a * (1 - tx) + b * tx) * (1 - ty) +
                                                               (c * (1 - tx) + d * tx) * ty));
            }
        }
    }
    for (float& z : hf.z) z += 0.5f * u(rng);
    return hf;
}

/// The height below which a fraction q of the valid cells lie: the bench's sea level, so that
/// the sea covers about q of any terrain (none on an inland tile whose edge is higher).
double Percentile(const Heightfield& hf, double q) {
    std::vector<float> z;
    for (size_t i = 0; i < hf.CellCount(); ++i)
        if (hf.valid[i]) z.push_back(hf.z[i]);
    if (z.empty()) return 0.0;
    const size_t k = std::min(z.size() - 1, size_t(q * double(z.size())));
    std::nth_element(z.begin(), z.begin() + ptrdiff_t(k), z.end());
    return z[k];
}

template <class F>
auto Timed(const char* step, F&& f) {
    const auto t0 = Clock::now();
    auto result = f();
    std::printf("  %-22s %9.3f s\n", step,
                std::chrono::duration<double>(Clock::now() - t0).count());
    return result;
}

void Run(const std::string& name, const Heightfield& hf, double seaLevel, double channelArea) {
    size_t valid = 0;
    for (uint8_t v : hf.valid) valid += v;
    std::printf("%s: %d x %d cells (%zu valid) of %.2f x %.2f m\n", name.c_str(), hf.width,
                hf.height, valid, hf.cellSizeX, hf.cellSizeY);
    const auto t0 = Clock::now();
    const auto sea = Timed("sea mask", [&] { return hydro::SeaMask(hf, seaLevel); });
    const auto filled =
        Timed("priority-flood fill", [&] { return hydro::FillDepressions(hf, &sea); });
    auto direction = Timed("D8 directions", [&] { return hydro::D8FlowDirections(hf, filled); });
    const auto flow = Timed("accumulation", [&] { return hydro::MakeFlowField(hf, direction); });
    const auto net =
        Timed("channel network", [&] { return hydro::ChannelNetwork(flow, channelArea, &sea); });
    const auto main = Timed("main river", [&] { return hydro::MainRiver(flow, net); });
    std::printf("  %-22s %9.3f s\n", "total",
                std::chrono::duration<double>(Clock::now() - t0).count());
    std::printf(
        "  sea %zu cells below %.1f m, %zu raised by filling, %zu channel heads >= %.2f km^2, "
        "%zu river cells, main river %zu cells; peak resident %.0f MiB\n",
        hydro::CountSet(sea), seaLevel, filled.raisedCells, net.reaches.size(), channelArea * 1e-6,
        net.CellCount(), main.size(), PeakResidentMiB());
}

}  // namespace
}  // namespace strata

int main(int argc, char** argv) {
    CLI::App app{"strata hydrology benchmark (single-threaded host code)"};
    int size = 4096;
    const std::string terrains = STRATA_TERRAINS_DIR;
    std::vector<std::string> dems = {terrains + "/jacksboro_fault_tn_srtm3.tif",
                                     terrains + "/kagwene_cameroon_30m_utm32n.tif"};
    app.add_option("--size", size, "Synthetic terrain size (cells a side, 0 = none)")
        ->capture_default_str();
    app.add_option("--dem", dems, "Real DEMs (full build only)")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    std::printf("device: host CPU, one thread (%u hardware threads reported)\n",
                std::thread::hardware_concurrency());
    try {
#ifdef STRATA_HYDRO_BENCH_GDAL
        for (const std::string& path : dems) {
            if (!std::filesystem::exists(path)) {
                std::printf("%s: missing, skipped\n", path.c_str());
                continue;
            }
            const strata::Heightfield hf = strata::ReadHeightfield(path);
            strata::Run(std::filesystem::path(path).filename().string(), hf,
                        strata::Percentile(hf, 0.10), 1e6);
        }
#endif
        if (size > 0) {
            const strata::Heightfield hf = strata::FractalTerrain(size, 10.0, 15);
            strata::Run("synthetic fractal", hf, strata::Percentile(hf, 0.10), 1e6);
        }
    } catch (const strata::Error& e) {
        std::fprintf(stderr, "strata_hydrology_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}

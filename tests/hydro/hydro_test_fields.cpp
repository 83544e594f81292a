// Synthetic heightfields and brute-force references for the hydrology tests.
#include "hydro_test_fields.h"

#include <algorithm>
#include <limits>
#include <random>

#include "src/hydro/d8.h"

namespace strata::hydro::test {

Heightfield MakeField(int width, int height, const std::function<float(int, int)>& f,
                      double cellSizeX, double cellSizeY) {
    Heightfield hf;
    hf.width = width;
    hf.height = height;
    hf.cellSizeX = cellSizeX;
    hf.cellSizeY = cellSizeY;
    hf.z.resize(hf.CellCount());
    hf.valid.assign(hf.CellCount(), 1);
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) hf.z[hf.Index(col, row)] = f(col, row);
    return hf;
}

Heightfield RandomField(int width, int height, uint32_t seed, int levels, double nodataFraction) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uniform(0.0f, 100.0f);
    std::uniform_int_distribution<int> level(0, std::max(0, levels - 1));
    Heightfield hf = MakeField(
        width, height, [&](int, int) { return levels > 0 ? float(level(rng)) : uniform(rng); });
    // Nodata blobs: a random cell and some of its neighbours.
    std::uniform_int_distribution<int> col(0, width - 1), row(0, height - 1), dir(0, 7);
    const size_t target = size_t(nodataFraction * double(hf.CellCount()));
    size_t holes = 0;
    while (holes < target) {
        int c = col(rng), r = row(rng);
        for (int k = 0; k < 4 && holes < target; ++k) {
            if (c >= 0 && r >= 0 && c < width && r < height && hf.IsValid(c, r)) {
                hf.valid[hf.Index(c, r)] = 0;
                hf.z[hf.Index(c, r)] = -9999.0f;
                ++holes;
            }
            const int d = dir(rng);
            c += kD8Cols[d];
            r += kD8Rows[d];
        }
    }
    return hf;
}

std::vector<float> BruteForceFill(const Heightfield& hf, const std::vector<uint8_t>* sinks) {
    const Grid grid(hf);
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> w(hf.CellCount(), inf);
    for (int row = 0; row < hf.height; ++row)
        for (int col = 0; col < hf.width; ++col) {
            const size_t i = hf.Index(col, row);
            if (!hf.valid[i]) {
                w[i] = hf.z[i];
                continue;
            }
            bool outlet = grid.OnEdge(col, row) || (sinks && (*sinks)[i]);
            for (int d = 0; d < 8; ++d)
                if (grid.Inside(col + kD8Cols[d], row + kD8Rows[d]) &&
                    !hf.IsValid(col + kD8Cols[d], row + kD8Rows[d]))
                    outlet = true;
            if (outlet) w[i] = hf.z[i];
        }
    for (bool changed = true; changed;) {
        changed = false;
        for (int row = 0; row < hf.height; ++row)
            for (int col = 0; col < hf.width; ++col) {
                const size_t i = hf.Index(col, row);
                if (!hf.valid[i]) continue;
                float lowest = inf;
                for (int d = 0; d < 8; ++d) {
                    const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
                    if (grid.Inside(nc, nr) && hf.IsValid(nc, nr))
                        lowest = std::min(lowest, w[hf.Index(nc, nr)]);
                }
                const float candidate = std::max(hf.z[i], lowest);
                if (candidate < w[i]) w[i] = candidate, changed = true;
            }
    }
    return w;
}

std::vector<uint32_t> BruteForceAccumulation(const FlowField& flow) {
    std::vector<uint32_t> acc(flow.CellCount(), 0);
    for (size_t i = 0; i < flow.CellCount(); ++i) {
        if (flow.direction[i] == kD8NoData) continue;
        for (std::optional<size_t> c = i; c; c = flow.Receiver(*c)) ++acc[*c];
    }
    return acc;
}

long StepsToOutlet(const FlowField& flow, size_t i) {
    long steps = 0;
    size_t c = i;
    while (!flow.IsOutlet(c)) {
        if (flow.direction[c] == kD8NoData || steps > long(flow.CellCount())) return -1;
        c = *flow.Receiver(c);
        ++steps;
    }
    return flow.direction[c] == kD8NoData ? -1 : steps;
}

}  // namespace strata::hydro::test

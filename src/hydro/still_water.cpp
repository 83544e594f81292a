// Still water: a stack-based 8-connected flood fill below a level (no recursion, so an
// 8192 x 8192 sea does not overflow the call stack).
#include "src/hydro/still_water.h"

#include <algorithm>
#include <numeric>

#include "src/hydro/d8.h"

namespace strata::hydro {

namespace {

/// Floods from the cells on `stack` through valid cells strictly below `level`, marking them.
/// Cells already marked stop the flood: sources are processed from the highest level down, so
/// a marked cell's whole below-`level` component is already marked (it was reached under a
/// level at least as high, whose component contains this one's).
void FloodBelow(const Heightfield& hf, double level, std::vector<uint32_t>& stack,
                std::vector<uint8_t>& wet) {
    const Grid grid(hf);
    while (!stack.empty()) {
        const uint32_t c = stack.back();
        stack.pop_back();
        const int col = int(c % uint32_t(hf.width)), row = int(c / uint32_t(hf.width));
        for (uint8_t d = 0; d < 8; ++d) {
            const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
            if (!grid.Inside(nc, nr)) continue;
            const size_t n = hf.Index(nc, nr);
            if (wet[n] || !hf.valid[n] || !(double(hf.z[n]) < level)) continue;
            wet[n] = 1;
            stack.push_back(uint32_t(n));
        }
    }
}

bool NextToNodata(const Heightfield& hf, int col, int row) {
    const Grid grid(hf);
    for (uint8_t d = 0; d < 8; ++d) {
        const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
        if (grid.Inside(nc, nr) && !hf.IsValid(nc, nr)) return true;
    }
    return false;
}

}  // namespace

std::vector<uint8_t> StillWaterMask(const Heightfield& hf, const StillWaterSources& sources) {
    CheckHydrologyInput(hf, "still water");
    const Grid grid(hf);
    std::vector<uint8_t> wet(hf.CellCount(), 0);
    std::vector<uint32_t> stack;
    auto seed = [&](int col, int row, double level) {
        const size_t i = hf.Index(col, row);
        if (wet[i] || !hf.valid[i] || !(double(hf.z[i]) < level)) return;
        wet[i] = 1;
        stack.push_back(uint32_t(i));
    };

    // Sources from the highest level down (see FloodBelow); the sea is one source.
    struct Source {
        double level;
        int lake;  // -1 = the sea
    };
    std::vector<Source> order;
    if (sources.seaLevel) order.push_back({*sources.seaLevel, -1});
    for (size_t k = 0; k < sources.lakes.size(); ++k)
        order.push_back({sources.lakes[k].level, int(k)});
    std::stable_sort(order.begin(), order.end(),
                     [](const Source& a, const Source& b) { return a.level > b.level; });

    for (const Source& s : order) {
        if (s.lake >= 0) {
            const LakeSeed& lake = sources.lakes[size_t(s.lake)];
            if (grid.Inside(lake.col, lake.row)) seed(lake.col, lake.row, s.level);
        } else {
            for (int row = 0; row < hf.height; ++row)
                for (int col = 0; col < hf.width; ++col) {
                    const bool edge = grid.OnEdge(col, row) ||
                                      (sources.nodataBorderIsEdge && NextToNodata(hf, col, row));
                    if (edge) seed(col, row, s.level);
                }
        }
        FloodBelow(hf, s.level, stack, wet);
    }
    return wet;
}

std::vector<uint8_t> SeaMask(const Heightfield& hf, double level) {
    StillWaterSources sources;
    sources.seaLevel = level;
    return StillWaterMask(hf, sources);
}

size_t CountSet(const std::vector<uint8_t>& mask) {
    return size_t(std::count_if(mask.begin(), mask.end(), [](uint8_t v) { return v != 0; }));
}

}  // namespace strata::hydro

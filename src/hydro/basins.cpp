#include "src/hydro/basins.h"

#include <algorithm>

#include "src/hydro/d8.h"

namespace strata::hydro {

std::vector<ClosedBasin> ClosedBasins(const Heightfield& hf, const FilledSurface& filled,
                                      size_t minCells) {
    const Grid grid(hf);
    const double cellArea = hf.cellSizeX * hf.cellSizeY;
    std::vector<uint8_t> seen(hf.CellCount(), 0);
    std::vector<uint32_t> stack;
    std::vector<ClosedBasin> basins;
    auto raised = [&](size_t c) { return hf.valid[c] && filled.z[c] > hf.z[c]; };
    for (size_t start = 0; start < hf.CellCount(); ++start) {
        if (seen[start] || !raised(start)) continue;
        ClosedBasin b;
        size_t deepest = start;
        seen[start] = 1;
        stack.assign(1, uint32_t(start));
        while (!stack.empty()) {
            const uint32_t c = stack.back();
            stack.pop_back();
            ++b.cells;
            b.volume += (double(filled.z[c]) - double(hf.z[c])) * cellArea;
            if (hf.z[c] < hf.z[deepest] || (hf.z[c] == hf.z[deepest] && c < deepest)) deepest = c;
            const int col = int(c % uint32_t(hf.width)), row = int(c / uint32_t(hf.width));
            for (uint8_t d = 0; d < 8; ++d) {
                const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
                if (!grid.Inside(nc, nr)) continue;
                const size_t n = hf.Index(nc, nr);
                if (seen[n] || !raised(n)) continue;
                seen[n] = 1;
                stack.push_back(uint32_t(n));
            }
        }
        if (b.cells < minCells) continue;
        b.col = int(deepest % size_t(hf.width));
        b.row = int(deepest / size_t(hf.width));
        b.spillHeight = filled.z[deepest];
        b.maxDepth = double(filled.z[deepest]) - double(hf.z[deepest]);
        basins.push_back(b);
    }
    std::sort(basins.begin(), basins.end(), [](const ClosedBasin& a, const ClosedBasin& b) {
        return a.volume != b.volume ? a.volume > b.volume
                                    : (a.row != b.row ? a.row < b.row : a.col < b.col);
    });
    return basins;
}

double SpillHeightAt(const FilledSurface& filled, int col, int row) {
    return filled.z[size_t(row) * size_t(filled.width) + size_t(col)];
}

}  // namespace strata::hydro

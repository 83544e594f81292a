// D8 steepest descent on the filled surface, and O(N) flow accumulation.
#include "src/hydro/flow_routing.h"

#include <string>

#include "src/common/error.h"

namespace strata::hydro {

std::optional<size_t> FlowField::Receiver(size_t i) const {
    const uint8_t d = direction[i];
    if (d >= 8) return std::nullopt;
    return size_t(ptrdiff_t(i) + Grid(width, height).Offset(d));
}

std::vector<uint8_t> D8FlowDirections(const Heightfield& hf, const FilledSurface& filled) {
    CheckHydrologyInput(hf, "D8 directions");
    if (filled.width != hf.width || filled.height != hf.height ||
        filled.z.size() != hf.CellCount() || filled.floodDirection.size() != hf.CellCount())
        throw Error("D8 directions", "the filled surface does not match the heightfield");
    const Grid grid(hf);
    const D8Distances dist(hf.cellSizeX, hf.cellSizeY);
    std::vector<uint8_t> direction(filled.floodDirection);
    for (int row = 1; row + 1 < hf.height; ++row)
        for (int col = 1; col + 1 < hf.width; ++col) {
            const size_t i = hf.Index(col, row);
            if (direction[i] >= 8) continue;  // outlet or nodata
            const float zi = filled.z[i];
            double steepest = 0.0;
            for (uint8_t d = 0; d < 8; ++d) {
                const size_t m = size_t(ptrdiff_t(i) + grid.Offset(d));
                if (!hf.valid[m] || !(filled.z[m] < zi)) continue;
                const double slope = (double(zi) - double(filled.z[m])) / dist.d[d];
                if (slope > steepest) steepest = slope, direction[i] = d;
            }
        }
    return direction;
}

std::vector<uint32_t> FlowAccumulation(const std::vector<uint8_t>& direction, int width,
                                       int height) {
    const Grid grid(width, height);
    const size_t n = grid.Size();
    if (direction.size() != n)
        throw Error("flow accumulation", "the direction raster has " +
                                             std::to_string(direction.size()) + " cells, not " +
                                             std::to_string(n));
    // In-degree: how many neighbours drain into each cell (at most 8). kDone marks cells
    // whose accumulation is complete and already passed downstream.
    constexpr uint8_t kDone = 255;
    std::vector<uint8_t> inflows(n, 0);
    std::vector<uint32_t> acc(n, 0);
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            const size_t i = size_t(row) * size_t(width) + size_t(col);
            const uint8_t d = direction[i];
            if (d == kD8NoData) continue;
            acc[i] = 1;
            if (d == kD8Outlet) continue;
            const int rc = col + (d < 8 ? kD8Cols[d] : 0), rr = row + (d < 8 ? kD8Rows[d] : 0);
            if (d >= 8 || !grid.Inside(rc, rr) ||
                direction[size_t(rr) * size_t(width) + size_t(rc)] == kD8NoData)
                throw Error("flow accumulation",
                            "cell (" + std::to_string(col) + ", " + std::to_string(row) +
                                ") drains off the raster, into nodata or has an unknown code " +
                                std::to_string(int(d)));
            ++inflows[size_t(ptrdiff_t(i) + grid.Offset(d))];
        }
    // Every cell with no inflow starts a walk downstream that passes its total on and goes on
    // through each cell whose last inflow it delivers; each cell is walked exactly once.
    size_t walked = 0, valid = 0;
    for (size_t start = 0; start < n; ++start) {
        if (direction[start] == kD8NoData) continue;
        ++valid;
        if (inflows[start] != 0) continue;  // waits for an upstream walk, or is done
        size_t c = start;
        while (true) {
            inflows[c] = kDone;
            ++walked;
            if (direction[c] >= 8) break;
            const size_t r = size_t(ptrdiff_t(c) + grid.Offset(direction[c]));
            acc[r] += acc[c];
            if (--inflows[r] != 0) break;
            c = r;
        }
    }
    if (walked != valid)
        throw Error("flow accumulation", std::to_string(valid - walked) +
                                             " cells drain in a cycle: the directions are not "
                                             "a drainage tree");
    return acc;
}

FlowField MakeFlowField(const Heightfield& hf, std::vector<uint8_t> direction) {
    FlowField flow;
    flow.width = hf.width;
    flow.height = hf.height;
    flow.cellSizeX = hf.cellSizeX;
    flow.cellSizeY = hf.cellSizeY;
    flow.accumulation = FlowAccumulation(direction, hf.width, hf.height);
    flow.direction = std::move(direction);
    return flow;
}

FlowField RouteFlow(const Heightfield& hf, const std::vector<uint8_t>* sinks) {
    std::vector<uint8_t> direction;
    {
        const FilledSurface filled = FillDepressions(hf, sinks);
        direction = D8FlowDirections(hf, filled);
    }
    return MakeFlowField(hf, std::move(direction));
}

}  // namespace strata::hydro

// Priority-Flood depression filling (Barnes, Lehman & Mulla 2014, Algorithm 2).
#include "src/hydro/priority_flood.h"

#include <queue>
#include <string>

#include "src/common/error.h"
#include "src/hydro/d8.h"

namespace strata::hydro {

namespace {

/// Not yet reached by the flood (a valid cell); replaced by a direction when it is.
constexpr uint8_t kUnflooded = 254;

struct OpenCell {
    float z;
    uint32_t index;
    // Lowest first; ties by index so that the flood order does not depend on the queue.
    bool operator>(const OpenCell& o) const { return z > o.z || (z == o.z && index > o.index); }
};

}  // namespace

FilledSurface FillDepressions(const Heightfield& hf, const std::vector<uint8_t>* sinks) {
    CheckHydrologyInput(hf, "depression filling");
    const size_t n = hf.CellCount();
    if (sinks && sinks->size() != n)
        throw Error("depression filling", "the sink mask has " + std::to_string(sinks->size()) +
                                              " cells, the heightfield " + std::to_string(n));
    const Grid grid(hf);
    FilledSurface out;
    out.width = hf.width;
    out.height = hf.height;
    out.z = hf.z;
    out.floodDirection.assign(n, kUnflooded);
    std::vector<uint8_t>& flooded = out.floodDirection;

    std::priority_queue<OpenCell, std::vector<OpenCell>, std::greater<OpenCell>> open;
    // Outlets start the flood at their own height.
    for (int row = 0; row < hf.height; ++row)
        for (int col = 0; col < hf.width; ++col) {
            const size_t i = hf.Index(col, row);
            if (!hf.valid[i]) {
                flooded[i] = kD8NoData;
                continue;
            }
            const bool edge = grid.OnEdge(col, row);
            const bool sink = sinks && (*sinks)[i] != 0;
            bool nextToNodata = false, nextToLand = false;  // land: valid and not a sink
            for (uint8_t d = 0; d < 8; ++d) {
                const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
                if (!grid.Inside(nc, nr)) continue;
                const size_t m = hf.Index(nc, nr);
                nextToNodata |= !hf.valid[m];
                nextToLand |= hf.valid[m] && !(sinks && (*sinks)[m] != 0);
            }
            if (!edge && !sink && !nextToNodata) continue;
            flooded[i] = kD8Outlet;
            // A sink inside the sea floods nothing: keep it out of the queue (an 8192^2 sea
            // would otherwise fill the priority queue with every one of its cells).
            if (sink && !nextToLand) continue;
            open.push({out.z[i], uint32_t(i)});
        }

    // The pit queue: cells flooded at the height of the cell that reached them (depressions
    // and flats), processed before the priority queue (they are no higher than its top).
    std::vector<uint32_t> pit;
    size_t pitHead = 0;
    while (pitHead < pit.size() || !open.empty()) {
        uint32_t c;
        if (pitHead < pit.size()) {
            c = pit[pitHead++];
            if (pitHead == pit.size()) pit.clear(), pitHead = 0;
        } else {
            c = open.top().index;
            open.pop();
        }
        const float zc = out.z[c];
        const int col = int(c % uint32_t(hf.width)), row = int(c / uint32_t(hf.width));
        for (uint8_t d = 0; d < 8; ++d) {
            const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
            if (!grid.Inside(nc, nr)) continue;
            const size_t m = hf.Index(nc, nr);
            if (flooded[m] != kUnflooded) continue;  // flooded already, or nodata
            flooded[m] = OppositeD8(d);              // m drains back to c
            if (out.z[m] <= zc) {
                if (out.z[m] < zc) ++out.raisedCells;
                out.z[m] = zc;
                pit.push_back(uint32_t(m));
            } else {
                open.push({out.z[m], uint32_t(m)});
            }
        }
    }
    return out;
}

}  // namespace strata::hydro

// Priority-Flood depression filling (Barnes, Lehman & Mulla 2014, Algorithm 2) with the slope
// tracing of Zhou, Sun & Fu (2016), which keeps most cells out of the priority queue.
#include "src/hydro/priority_flood.h"

#include <string>

#include "src/common/error.h"
#include "src/hydro/d8.h"
#include "src/hydro/radix_heap.h"

namespace strata::hydro {

namespace {

/// Not yet reached by the flood (a valid cell); replaced by a direction when it is.
constexpr uint8_t kUnflooded = 254;

/// Outlets start the flood at their own height: every valid cell on the grid's edge, next to
/// nodata, or marked a sink. Nodata cells are marked so.
void SeedOutlets(const Heightfield& hf, const Grid& grid, const std::vector<uint8_t>* sinks,
                 FilledSurface& out, RadixHeap& open) {
    std::vector<uint8_t>& flooded = out.floodDirection;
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
            open.Push(OrderedKey(out.z[i]), uint32_t(i));
        }
}

/// Floods from the seeded queue until every cell reachable from an outlet is flooded.
///
/// The pit queue (Barnes): cells flooded at the level of the cell that reached them, i.e.
/// depressions and flats, first in first out so that flats drain along a breadth-first
/// front. The slope stack (Zhou et al.): cells higher than the cell that reached them. Such
/// a cell drains through that lower cell, so its filled height is its own and it can be
/// processed at once, in any order, instead of waiting in the priority queue; it enters the
/// priority queue only if it has an unflooded neighbour at most as high as itself, whose
/// level the flood's order must decide. Both are emptied before the next priority pop.
void Flood(const Heightfield& hf, const Grid& grid, FilledSurface& out, RadixHeap& open) {
    std::vector<uint8_t>& flooded = out.floodDirection;
    std::vector<uint32_t> pit, slope;
    size_t pitHead = 0;
    while (true) {
        uint32_t c;
        bool onSlope = false;
        if (pitHead < pit.size()) {
            c = pit[pitHead++];
            if (pitHead == pit.size()) pit.clear(), pitHead = 0;
        } else if (!slope.empty()) {
            c = slope.back();
            slope.pop_back();
            onSlope = true;
        } else if (!open.Empty()) {
            c = open.Pop().value;
        } else {
            break;
        }
        const float zc = out.z[c];
        const int col = int(c % uint32_t(hf.width)), row = int(c / uint32_t(hf.width));
        bool lowerUnflooded = false;
        for (uint8_t d = 0; d < 8; ++d) {
            const int nc = col + kD8Cols[d], nr = row + kD8Rows[d];
            if (!grid.Inside(nc, nr)) continue;
            const size_t m = hf.Index(nc, nr);
            if (flooded[m] != kUnflooded) continue;  // flooded already, or nodata
            if (out.z[m] > zc) {
                flooded[m] = OppositeD8(d);  // m drains back to c
                slope.push_back(uint32_t(m));
            } else if (onSlope) {
                lowerUnflooded = true;  // left to the priority queue's order
            } else {
                flooded[m] = OppositeD8(d);
                if (out.z[m] < zc) ++out.raisedCells;
                out.z[m] = zc;
                pit.push_back(uint32_t(m));
            }
        }
        if (lowerUnflooded) open.Push(OrderedKey(zc), c);
    }
}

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

    // The priority queue, lowest first. Monotone: it only ever receives cells higher than the
    // level being flooded, so a radix heap serves.
    RadixHeap open;
    SeedOutlets(hf, grid, sinks, out, open);
    Flood(hf, grid, out, open);
    return out;
}

}  // namespace strata::hydro

// Depression filling by Priority-Flood: R. Barnes, C. Lehman, D. Mulla (2014), "Priority-flood:
// An optimal depression-filling and watershed-labeling algorithm for digital elevation models",
// Computers & Geosciences 62:117-127, doi:10.1016/j.cageo.2013.04.024 (Algorithm 2, the
// "improved" variant whose plain FIFO queue takes the cells of depressions and flats without
// the priority queue's log N), with the slope tracing of G. Zhou, Z. Sun, S. Fu (2016), "An
// efficient variant of the Priority-Flood algorithm for filling depressions in raster digital
// elevation models", Computers & Geosciences 90:87-96, doi:10.1016/j.cageo.2016.02.021: cells
// above the one that reaches them are processed at once, not through the priority queue.
#pragma once

#include <cstdint>
#include <vector>

#include "src/terrain/heightfield.h"

namespace strata::hydro {

/// A heightfield with its depressions filled, and the order of the flood that filled it.
struct FilledSurface {
    int width = 0, height = 0;
    /// The lowest surface >= the terrain on which every valid cell has a non-ascending path to
    /// an outlet (depressions filled flat to their spill height). Nodata cells keep hf.z.
    std::vector<float> z;
    /// The D8 code (src/hydro/d8.h) of the neighbour that flooded each cell: it is at most as
    /// high on the filled surface and was flooded earlier, so following these codes always
    /// reaches an outlet. On flats (filled lakes included) they point along the flood's
    /// breadth-first front back to where it entered the flat, i.e. towards the spill point:
    /// this resolves flats without Barnes's epsilon variant (Algorithm 3), which would raise
    /// every flat cell by one float step per cell from the outlet and so bend large flats.
    /// kD8Outlet for outlets, kD8NoData for nodata.
    std::vector<uint8_t> floodDirection;
    size_t raisedCells = 0;  ///< cells the filling raised above the terrain
};

/// Fills the depressions of hf. Outlets, where the flood starts and water leaves the raster:
/// valid cells on the raster's edge, valid cells next to nodata, and valid cells with a
/// nonzero value in `sinks` (e.g. the sea mask; null = none; else the heightfield's size).
/// O(N): only cells with a lower or equal unflooded neighbour pass through the priority
/// queue, a radix heap on the heights' 32 bits (radix_heap.h: O(1) push, at most 32 moves per
/// entry), the others (slopes, depressions, flats) go through plain queues. Memory: the
/// result (5 bytes per cell) plus the queues (8 bytes per priority-queue entry, 4 per pit or
/// slope entry: the flood's fronts, not the raster). Throws strata::Error on a malformed
/// heightfield or sinks size.
FilledSurface FillDepressions(const Heightfield& hf, const std::vector<uint8_t>* sinks = nullptr);

}  // namespace strata::hydro

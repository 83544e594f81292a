// Closed basins: the depressions Priority-Flood fills, each a lake that would stand in the
// terrain up to its spill height. `strata info` lists them as lake seeds for water.fill = "lake".
#pragma once

#include <cstddef>
#include <vector>

#include "src/hydro/priority_flood.h"
#include "src/terrain/heightfield.h"

namespace strata::hydro {

/// One depression: the 8-connected cells the filling raised, and the lake they would hold.
struct ClosedBasin {
    int col = 0, row = 0;    ///< its deepest cell (the first in row-major order on ties)
    double spillHeight = 0;  ///< the filled surface there: the lake's level at the brim (m)
    double maxDepth = 0;     ///< spill height minus the deepest cell's height (m)
    size_t cells = 0;        ///< cells below the spill height
    double volume = 0;       ///< water it holds at the brim (m^3), cell areas from hf
};

/// The closed basins of `hf` (filled by FillDepressions), deepest volume first; those under
/// `minCells` cells are left out. O(N).
std::vector<ClosedBasin> ClosedBasins(const Heightfield& hf, const FilledSurface& filled,
                                      size_t minCells = 1);

/// The spill height of the basin holding (col, row): the filled surface there. Equal to the
/// terrain's height where the cell drains to an outlet without being raised.
double SpillHeightAt(const FilledSurface& filled, int col, int row);

}  // namespace strata::hydro

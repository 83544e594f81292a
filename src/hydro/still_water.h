// Still water where the terrain holds it: the sea below a level connected to the raster edge,
// and lakes below their own level connected to a seed point. Closed pits above the level stay
// dry, unlike "every cell below water.level".
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "src/terrain/heightfield.h"

namespace strata::hydro {

/// A lake: the water connected to (col, row) through cells below `level` (m).
struct LakeSeed {
    int col = 0, row = 0;
    double level = 0.0;
};

/// Where still water comes from.
struct StillWaterSources {
    /// The sea: cells below this level connected to a valid cell on the raster's edge.
    std::optional<double> seaLevel;
    std::vector<LakeSeed> lakes;
    /// Also count valid cells next to nodata as the sea's edge (a DEM clipped to a coastline
    /// with nodata offshore). Off by default: nodata is then a wall like dry land.
    bool nodataBorderIsEdge = false;
};

/// The still-water mask: 1 where a cell's terrain is strictly below the level of a source it
/// is 8-connected to through cells that are all below that level, else 0 (row-major, the
/// heightfield's size). Nodata cells are never water and never connect two wet cells. A lake
/// seed on nodata, outside the raster or on terrain at or above its level floods nothing.
/// O(N) time (one pass over the cells per source, stopped at what earlier sources flooded),
/// one byte per cell plus the flood stack. Throws strata::Error on a malformed heightfield.
std::vector<uint8_t> StillWaterMask(const Heightfield& hf, const StillWaterSources& sources);

/// The sea alone: StillWaterMask(hf, {.seaLevel = level}).
std::vector<uint8_t> SeaMask(const Heightfield& hf, double level);

/// The number of cells set in a mask.
size_t CountSet(const std::vector<uint8_t>& mask);

}  // namespace strata::hydro

// D8 flow routing (O'Callaghan & Mark 1984, "The extraction of drainage networks from digital
// elevation data", CVGIP 28:323-344) on a depression-filled surface, and flow accumulation.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "src/hydro/d8.h"
#include "src/hydro/priority_flood.h"
#include "src/terrain/heightfield.h"

namespace strata::hydro {

/// Where each cell's water goes and how much passes through it.
struct FlowField {
    int width = 0, height = 0;
    double cellSizeX = 1.0, cellSizeY = 1.0;  ///< metres, from the heightfield
    /// D8 code per cell (src/hydro/d8.h): the receiving neighbour, kD8Outlet or kD8NoData.
    std::vector<uint8_t> direction;
    /// Valid cells whose water passes through each cell, itself included (0 for nodata).
    std::vector<uint32_t> accumulation;

    size_t CellCount() const { return size_t(width) * size_t(height); }
    /// Every cell of a Heightfield has the same plan area (the reader sets the cell size at
    /// the raster's centre for geographic rasters).
    double CellArea() const { return cellSizeX * cellSizeY; }
    /// The area (m^2) draining through cell i, itself included.
    double ContributingArea(size_t i) const { return double(accumulation[i]) * CellArea(); }
    bool IsOutlet(size_t i) const { return direction[i] == kD8Outlet; }
    /// The cell that i drains to; none for outlets and nodata.
    std::optional<size_t> Receiver(size_t i) const;
};

/// D8 directions on the filled surface: each valid non-outlet cell drains to the neighbour of
/// steepest descent, (z - z_n) / distance with distances cellSizeX, cellSizeY and
/// hypot(cellSizeX, cellSizeY) (ties: the first in code order). Cells with no strictly lower
/// neighbour (flats of the filled surface) take filled.floodDirection, towards where the flood
/// entered the flat. The result is acyclic (descent strictly lowers the surface; flood
/// directions never rise and point to cells flooded earlier), so every valid cell drains to an
/// outlet. O(N), one byte per cell.
std::vector<uint8_t> D8FlowDirections(const Heightfield& hf, const FilledSurface& filled);

/// Flow accumulation over D8 directions: the number of valid cells draining through each
/// cell. O(N) in topological order (Kahn's in-degree peeling, walked downstream from each
/// cell nothing drains into), without recursion or a queue: one byte of in-degree per cell
/// beyond the result. Throws strata::Error if the directions contain a cycle.
std::vector<uint32_t> FlowAccumulation(const std::vector<uint8_t>& direction, int width,
                                       int height);

/// Depression filling, D8 directions and accumulation in one call (the filled surface is
/// freed before the accumulation is computed). `sinks` as for FillDepressions.
FlowField RouteFlow(const Heightfield& hf, const std::vector<uint8_t>* sinks = nullptr);

/// A FlowField from directions computed elsewhere (accumulation computed here).
FlowField MakeFlowField(const Heightfield& hf, std::vector<uint8_t> direction);

}  // namespace strata::hydro

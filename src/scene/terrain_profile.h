// TerrainProfile: the heightfield as the scene planner sees it, made once in O(cells).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "src/terrain/heightfield.h"

namespace strata {

/// Per input cell, or per block of b x b cells for inputs above kMaxProfileEntries cells (the
/// planner's cost stays bounded at any input size): height, slope and area. Local coordinates
/// as the scene builder's (x = col * cellSizeX, y = (height - 1 - row) * cellSizeY).
struct TerrainProfile {
    static constexpr size_t kMaxProfileEntries = size_t(1) << 20;

    int nx = 0, ny = 0;  ///< entries per row and column
    int block = 1;       ///< input cells per entry along each axis
    std::vector<float>
        height;                ///< mean valid height + input.height_offset (m); closed holes filled
    std::vector<float> slope;  ///< mean |dz/dx| + |dz/dy| of the entry's cells
    std::vector<float> area;   ///< m^2 the entry stands for
    std::vector<uint8_t> closed;  ///< 1 where the entry had no valid cell (nodata, closed rock)
    double originX = 0.0, originY = 0.0;  ///< local centre of entry (0, 0)
    double stepX = 1.0, stepY = 1.0;      ///< local distance between entry centres (m)
    double sizeX = 0.0, sizeY = 0.0;      ///< simulated extent (m), as the scene builder's
    double lo = 0.0, hi = 0.0;            ///< valid height range (+ offset)
    double cellSize = 1.0;                ///< the input's smaller cell size (m)
    size_t validCells = 0;

    size_t Index(int i, int j) const { return size_t(j) * size_t(nx) + size_t(i); }
    double X(int i) const { return originX + i * stepX; }
    double Y(int j) const { return originY - j * stepY; }
    /// Area (m^2) of terrain below `level`.
    double WetArea(double level) const;
    /// The height below which `fraction` of the area lies.
    double HeightQuantile(double fraction) const;
};

/// Throws strata::Error when the heightfield has no valid cell or fewer than 2 x 2 cells.
TerrainProfile ProfileTerrain(const Heightfield& terrain, double heightOffset);

}  // namespace strata

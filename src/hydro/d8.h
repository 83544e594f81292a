// D8 neighbourhood (O'Callaghan & Mark 1984): the eight neighbours of a raster cell, their
// direction codes and their centre-to-centre distances on anisotropic cells.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "src/terrain/heightfield.h"

namespace strata::hydro {

/// Direction codes 0..7 name the neighbour a cell drains to, clockwise from east in raster
/// order (row 0 first, so "south" is row + 1): E, SE, S, SW, W, NW, N, NE.
inline constexpr int kD8Cols[8] = {1, 1, 0, -1, -1, -1, 0, 1};
inline constexpr int kD8Rows[8] = {0, 1, 1, 1, 0, -1, -1, -1};
/// The cell is an outlet: its water leaves the raster (edge, nodata or a sink such as the sea).
inline constexpr uint8_t kD8Outlet = 8;
/// The cell is nodata: no water, no flow.
inline constexpr uint8_t kD8NoData = 255;

/// The code of the opposite direction (the neighbour's view back to the cell).
constexpr uint8_t OppositeD8(uint8_t d) { return uint8_t((d + 4) & 7); }
/// Diagonal directions have odd codes.
constexpr bool IsDiagonalD8(uint8_t d) { return (d & 1) != 0; }

/// Centre-to-centre distances (m) to the eight neighbours: cellSizeX along rows, cellSizeY
/// along columns, hypot(cellSizeX, cellSizeY) diagonally (sqrt(2) * cell when square).
struct D8Distances {
    double d[8];
    explicit D8Distances(double cellSizeX, double cellSizeY) {
        const double diagonal = std::hypot(cellSizeX, cellSizeY);
        for (int k = 0; k < 8; ++k)
            d[k] = kD8Rows[k] == 0 ? cellSizeX : kD8Cols[k] == 0 ? cellSizeY : diagonal;
    }
};

/// Raster geometry for neighbour arithmetic on row-major indices.
struct Grid {
    int width = 0, height = 0;
    explicit Grid(int w, int h) : width(w), height(h) {}
    explicit Grid(const Heightfield& hf) : width(hf.width), height(hf.height) {}
    size_t Size() const { return size_t(width) * size_t(height); }
    bool Inside(int col, int row) const {
        return col >= 0 && row >= 0 && col < width && row < height;
    }
    bool OnEdge(int col, int row) const {
        return col == 0 || row == 0 || col == width - 1 || row == height - 1;
    }
    /// The index offset of direction d (valid for a neighbour inside the grid).
    ptrdiff_t Offset(uint8_t d) const { return ptrdiff_t(kD8Rows[d]) * width + kD8Cols[d]; }
};

/// Throws strata::Error when hf's arrays do not match its size or the grid is too large for
/// 32-bit cell indices (2^32 - 1 cells, e.g. 65535 x 65535).
void CheckHydrologyInput(const Heightfield& hf, const char* what);

}  // namespace strata::hydro

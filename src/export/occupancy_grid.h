// OccupancyGrid: a dense voxel grid of solid rock, built from lattice-sampled solid particles.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace strata {

/// A dense boolean voxel grid. Voxel (i, j, k) covers origin + [i, i+1) * voxel along x (likewise
/// y, z); x varies fastest in `solid`.
struct OccupancyGrid {
    int nx = 0, ny = 0, nz = 0;
    double originX = 0, originY = 0, originZ = 0;  ///< local metres, lower corner of voxel 0,0,0
    double voxel = 1.0;
    std::vector<uint8_t> solid;  ///< 1 = rock, 0 = empty

    /// Linear index of voxel (i, j, k); the voxel must be inside the grid.
    size_t Index(int i, int j, int k) const { return (static_cast<size_t>(k) * ny + j) * nx + i; }
    /// Whether voxel (i, j, k) is rock; false outside the grid.
    bool At(int i, int j, int k) const {
        return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && solid[Index(i, j, k)];
    }
    /// Number of voxels, nx * ny * nz.
    size_t Size() const { return static_cast<size_t>(nx) * ny * nz; }
};

/// Voxelises solid particles (points on a lattice of `spacing`, positions in local metres) at
/// voxel = spacing: a voxel is solid when a particle lies in it. The grid is placed so that lattice
/// points sit at voxel centres; its bounds come from the points, padded by one empty voxel on every
/// side. No points give an empty 0x0x0 grid. Throws strata::Error when spacing <= 0.
OccupancyGrid VoxelizeParticles(const std::vector<std::array<float, 3>>& points, double spacing);

}  // namespace strata

// VoxelGround: rock voxels a body rests on and leans against (overhangs, pillars, cliffs).
#pragma once

#include <cstdint>
#include <vector>

#include "src/rigid/contact_surface.h"

namespace strata {

/// Solid voxels of side `voxel` on a grid (x fastest; voxel (i, j, k) centred at origin +
/// (i + 1/2, j + 1/2, k + 1/2) voxel). Beside the grid and below it everything is solid (the
/// domain's sides and floor), above it nothing. A body particle touches the rock as a sphere of
/// diameter d = 2 half touches each solid voxel's sphere of diameter `voxel`: with r_v the
/// distance to voxel v's centre, overlap delta_v = half + voxel / 2 - r_v along the unit
/// vector from v to the particle. The particle's contact is the sum s = sum_v delta_v n_v over
/// the 27 voxels around it: penetration |s| along s / |s|. On a flat face of voxels the voxel
/// below alone overlaps, so a particle on it rests as on a plane at the face; in a corner the
/// ground pushes it out of the corner; against a wall, sideways.
class VoxelGround final : public ContactSurface {
  public:
    /// Throws strata::Error for an empty grid, a non-positive voxel or a size mismatch.
    VoxelGround(int nx, int ny, int nz, double x0, double y0, double z0, double voxel,
                std::vector<uint8_t> solid);
    /// The top of the highest solid voxel of the column holding (x, y) (the grid's bottom for
    /// none; beside the grid, its top).
    double Height(double x, double y) const override;
    /// The lowest Height over the grid's columns, in O(1) (kept by Clear).
    double LowestHeight() const { return z0_ + (lowestTop_ + 1) * voxel_; }
    Eigen::Vector3d Normal(double, double) const override { return Eigen::Vector3d::UnitZ(); }
    GroundContact Touch(const Eigen::Vector3d& x, double half) const override;
    bool Solid(int i, int j, int k) const;
    /// The centre of the voxel of index (k ny + j) nx + i.
    Eigen::Vector3d Centre(size_t voxel) const;
    /// Empties the voxels of these indices ((k ny + j) nx + i; as if built without them), at a
    /// cost of their 3 x 3 x 3 blocks, not of the grid: rock dissolving or coming loose during a
    /// run updates the ground where it went. Throws strata::Error for an index off the grid.
    void Clear(const std::vector<size_t>& voxels);

  private:
    /// Some voxel of the 3 x 3 x 3 block around (i, j, k) is solid (the domain's sides too).
    bool AnySolidAround(int i, int j, int k) const;
    /// near_ for the whole grid: AnySolidAround at every voxel, by separable passes.
    void BuildNear();

    int nx_, ny_, nz_;
    double x0_, y0_, z0_, voxel_;
    std::vector<uint8_t> solid_;
    /// Per voxel: some voxel of its 3 x 3 x 3 block is solid (else nothing in it can touch).
    std::vector<uint8_t> near_;
    /// Per column (j nx + i): its highest solid voxel's k, -1 for none (Height in O(1), kept by
    /// Clear).
    std::vector<int> top_;
    int lowestTop_ = -1;  ///< the smallest of top_ (a cleared voxel only ever lowers a column)
};

}  // namespace strata

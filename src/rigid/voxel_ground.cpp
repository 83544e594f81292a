// VoxelGround: the summed sphere overlaps of a body particle with the rock voxels around it.
#include "src/rigid/voxel_ground.h"

#include <algorithm>
#include <cmath>

#include "src/common/error.h"

namespace strata {

VoxelGround::VoxelGround(int nx, int ny, int nz, double x0, double y0, double z0, double voxel,
                         std::vector<uint8_t> solid)
    : nx_(nx),
      ny_(ny),
      nz_(nz),
      x0_(x0),
      y0_(y0),
      z0_(z0),
      voxel_(voxel),
      solid_(std::move(solid)) {
    if (nx < 1 || ny < 1 || nz < 1 || !(voxel > 0.0))
        throw Error("voxel ground", "needs at least one voxel of positive size");
    if (solid_.size() != size_t(nx) * size_t(ny) * size_t(nz))
        throw Error("voxel ground", "solid flags do not match the grid");
    BuildNear();
    top_.assign(size_t(nx_) * size_t(ny_), -1);
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i)
            for (int k = nz_ - 1; k >= 0; --k)
                if (Solid(i, j, k)) {
                    top_[size_t(j) * size_t(nx_) + size_t(i)] = k;
                    break;
                }
    lowestTop_ = *std::min_element(top_.begin(), top_.end());
}

namespace {
/// v[t stride] for t = 0 .. count - 1 becomes the OR of itself and its two neighbours on that
/// line (`line`: scratch).
void OrWithNeighbours(uint8_t* v, size_t count, size_t stride, std::vector<uint8_t>& line) {
    line.resize(count);
    for (size_t t = 0; t < count; ++t) line[t] = v[t * stride];
    for (size_t t = 0; t < count; ++t)
        v[t * stride] = line[t] | (t > 0 ? line[t - 1] : 0) | (t + 1 < count ? line[t + 1] : 0);
}
}  // namespace

void VoxelGround::BuildNear() {
    // AnySolidAround at every voxel, as three 1-D passes (x, then y, then z) of a 3-wide OR over
    // the grid's voxels, then the voxels beside the domain's sides or on its floor, whose blocks
    // reach the solid outside: 3 reads per voxel per pass where the block took 27 (the Jacksboro
    // tile at 14 m has 0.3 G voxels, built when its first piece comes loose).
    const size_t nx = size_t(nx_), ny = size_t(ny_), nz = size_t(nz_), layer = nx * ny;
    near_ = solid_;
    std::vector<uint8_t> line;
#pragma omp parallel for schedule(static) private(line)
    for (long k = 0; k < long(nz); ++k)
        for (size_t j = 0; j < ny; ++j)
            OrWithNeighbours(&near_[size_t(k) * layer + j * nx], nx, 1, line);
#pragma omp parallel for schedule(static) private(line)
    for (long k = 0; k < long(nz); ++k)
        for (size_t i = 0; i < nx; ++i)
            OrWithNeighbours(&near_[size_t(k) * layer + i], ny, nx, line);
#pragma omp parallel for schedule(static) private(line)
    for (long j = 0; j < long(ny); ++j)
        for (size_t i = 0; i < nx; ++i)
            OrWithNeighbours(&near_[size_t(j) * nx + i], nz, layer, line);
    // Beside the sides and on the floor the block holds solid outside the grid (Solid); above
    // the top it holds none.
    std::fill(near_.begin(), near_.begin() + long(layer), uint8_t(1));
    for (size_t k = 0; k < nz; ++k) {
        uint8_t* slab = near_.data() + k * layer;
        std::fill(slab, slab + nx, uint8_t(1));
        std::fill(slab + (ny - 1) * nx, slab + layer, uint8_t(1));
        for (size_t j = 0; j < ny; ++j) slab[j * nx] = slab[j * nx + nx - 1] = 1;
    }
}

bool VoxelGround::AnySolidAround(int i, int j, int k) const {
    for (int c = k - 1; c <= k + 1; ++c)
        for (int b = j - 1; b <= j + 1; ++b)
            for (int a = i - 1; a <= i + 1; ++a)
                if (Solid(a, b, c)) return true;
    return false;
}

void VoxelGround::Clear(const std::vector<size_t>& voxels) {
    for (const size_t v : voxels) {
        if (v >= solid_.size()) throw Error("voxel ground", "voxel index off the grid");
        solid_[v] = 0;
    }
    // Only the blocks around a cleared voxel can have lost their last solid voxel, and only
    // its column its top.
    for (const size_t v : voxels) {
        const int i = int(v % size_t(nx_)), j = int(v / size_t(nx_) % size_t(ny_));
        const int k = int(v / (size_t(nx_) * size_t(ny_)));
        int& top = top_[size_t(j) * size_t(nx_) + size_t(i)];
        if (top == k)
            while (top >= 0 && !Solid(i, j, top)) --top;
        lowestTop_ = std::min(lowestTop_, top);
        for (int c = std::max(k - 1, 0); c <= std::min(k + 1, nz_ - 1); ++c)
            for (int b = std::max(j - 1, 0); b <= std::min(j + 1, ny_ - 1); ++b)
                for (int a = std::max(i - 1, 0); a <= std::min(i + 1, nx_ - 1); ++a)
                    near_[(size_t(c) * size_t(ny_) + size_t(b)) * size_t(nx_) + size_t(a)] =
                        AnySolidAround(a, b, c);
    }
}

bool VoxelGround::Solid(int i, int j, int k) const {
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || k < 0) return true;  // the domain's sides, floor
    if (k >= nz_) return false;
    return solid_[(size_t(k) * size_t(ny_) + size_t(j)) * size_t(nx_) + size_t(i)] != 0;
}

Eigen::Vector3d VoxelGround::Centre(size_t voxel) const {
    const size_t i = voxel % size_t(nx_), j = voxel / size_t(nx_) % size_t(ny_);
    const size_t k = voxel / (size_t(nx_) * size_t(ny_));
    return {x0_ + (double(i) + 0.5) * voxel_, y0_ + (double(j) + 0.5) * voxel_,
            z0_ + (double(k) + 0.5) * voxel_};
}

double VoxelGround::Height(double x, double y) const {
    const int i = int(std::floor((x - x0_) / voxel_)), j = int(std::floor((y - y0_) / voxel_));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return z0_ + nz_ * voxel_;  // beside: all solid
    return z0_ + (top_[size_t(j) * size_t(nx_) + size_t(i)] + 1) * voxel_;
}

GroundContact VoxelGround::Touch(const Eigen::Vector3d& x, double half) const {
    const int i = int(std::floor((x.x() - x0_) / voxel_));
    const int j = int(std::floor((x.y() - y0_) / voxel_));
    const int k = int(std::floor((x.z() - z0_) / voxel_));
    const bool inside = i >= 0 && j >= 0 && k >= 0 && i < nx_ && j < ny_ && k < nz_;
    if (inside && !near_[(size_t(k) * size_t(ny_) + size_t(j)) * size_t(nx_) + size_t(i)])
        return {-1.0, Eigen::Vector3d::UnitZ()};
    // Above the grid nothing is solid but the domain's sides, which reach up without end
    // (Solid): no piece leaves the domain over them.
    if (k >= nz_ + 1 && i > 0 && j > 0 && i < nx_ - 1 && j < ny_ - 1)
        return {-1.0, Eigen::Vector3d::UnitZ()};
    const double reach = half + 0.5 * voxel_;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int c = k - 1; c <= k + 1; ++c)
        for (int b = j - 1; b <= j + 1; ++b)
            for (int a = i - 1; a <= i + 1; ++a) {
                if (!Solid(a, b, c)) continue;
                const Eigen::Vector3d centre(x0_ + (a + 0.5) * voxel_, y0_ + (b + 0.5) * voxel_,
                                             z0_ + (c + 0.5) * voxel_);
                const Eigen::Vector3d r = x - centre;
                const double distance = r.norm();
                if (distance >= reach) continue;
                // A particle at a voxel's very centre is pushed up, out of the rock.
                sum += distance > 1e-12 ? (reach - distance) / distance * r
                                        : Eigen::Vector3d(0.0, 0.0, reach);
            }
    const double depth = sum.norm();
    if (!(depth > 0.0)) return {-1.0, Eigen::Vector3d::UnitZ()};
    return {depth, sum / depth};
}

}  // namespace strata

// VoxelGround: the contact of a body particle with rock voxels, and clearing voxels as rock
// dissolves or comes loose.
#include "src/rigid/voxel_ground.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/common/error.h"

namespace strata {
namespace {

constexpr double kVoxel = 0.5;

TEST(VoxelGround, AParticleOnAFlatFaceTouchesAsOnAPlaneAtTheFace) {
    // Two layers of voxels: the face at z = 1.
    const int n = 6;
    std::vector<uint8_t> solid(size_t(n) * n * n, 0);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) solid[(size_t(k) * n + j) * n + i] = 1;
    const VoxelGround ground(n, n, n, 0.0, 0.0, 0.0, kVoxel, solid);
    const double half = 0.5 * kVoxel;
    EXPECT_DOUBLE_EQ(ground.Height(1.3, 1.3), 1.0);
    // A particle over a voxel centre, its face 0.1 below the rock's face: only the voxel below
    // reaches it, 0.1 deep, straight up.
    const GroundContact touch = ground.Touch({1.25, 1.25, 1.0 + half - 0.1}, half);
    EXPECT_NEAR(touch.penetration, 0.1, 1e-12);
    EXPECT_NEAR(touch.normal.z(), 1.0, 1e-12);
    EXPECT_LT(ground.Touch({1.25, 1.25, 1.0 + half + 0.01}, half).penetration, 0.0);
}

/// Touch as the sum over the 27 voxels around x with no shortcut: what the ground's per-voxel
/// "anything solid around" flags may only skip where the sum is empty.
double EveryVoxelPenetration(const VoxelGround& g, double x0, double y0, double z0,
                             const Eigen::Vector3d& x, double half) {
    const int i = int(std::floor((x.x() - x0) / kVoxel)),
              j = int(std::floor((x.y() - y0) / kVoxel));
    const int k = int(std::floor((x.z() - z0) / kVoxel));
    const double reach = half + 0.5 * kVoxel;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int c = k - 1; c <= k + 1; ++c)
        for (int b = j - 1; b <= j + 1; ++b)
            for (int a = i - 1; a <= i + 1; ++a) {
                if (!g.Solid(a, b, c)) continue;
                const Eigen::Vector3d r =
                    x - Eigen::Vector3d(x0 + (a + 0.5) * kVoxel, y0 + (b + 0.5) * kVoxel,
                                        z0 + (c + 0.5) * kVoxel);
                if (r.norm() < reach) sum += (reach - r.norm()) / r.norm() * r;
            }
    return sum.norm() > 0.0 ? sum.norm() : -1.0;
}

TEST(VoxelGround, ItsShortcutNeverHidesAContact) {
    for (int trial = 0; trial < 6; ++trial) {
        const int nx = 5 + trial, ny = 9 - trial / 2, nz = 4 + trial;
        std::mt19937 rng(40 + trial);
        std::vector<uint8_t> solid(size_t(nx) * ny * nz);
        for (uint8_t& s : solid) s = rng() % (trial + 3) == 0;  // sparse to dense
        const VoxelGround g(nx, ny, nz, 1.0, -2.0, 0.5, kVoxel, solid);
        std::uniform_real_distribution<double> x(0.0, 1.0 + (nx + 2) * kVoxel),
            y(-3.0, -2.0 + (ny + 2) * kVoxel), z(0.0, 0.5 + (nz + 2) * kVoxel);
        int touching = 0;
        for (int p = 0; p < 20000; ++p) {
            const Eigen::Vector3d at(x(rng), y(rng), z(rng));
            const double every = EveryVoxelPenetration(g, 1.0, -2.0, 0.5, at, 0.5 * kVoxel);
            ASSERT_EQ(g.Touch(at, 0.5 * kVoxel).penetration, every)  // the same sums
                << "trial " << trial << " at " << at.transpose();
            touching += every > 0.0;
        }
        EXPECT_GT(touching, 500);
    }
}

TEST(VoxelGround, ClearingVoxelsGivesTheGroundBuiltWithoutThem) {
    const int nx = 9, ny = 7, nz = 8;
    std::mt19937 rng(16);
    std::vector<uint8_t> solid(size_t(nx) * ny * nz);
    for (uint8_t& s : solid) s = rng() % 3 != 0;
    VoxelGround cleared(nx, ny, nz, 1.0, -2.0, 0.5, kVoxel, solid);
    // Clear a third of the solid voxels in two batches, as two labellings would.
    std::vector<size_t> first, second;
    for (size_t v = 0; v < solid.size(); ++v)
        if (solid[v] && rng() % 3 == 0) {
            (first.size() <= second.size() ? first : second).push_back(v);
            solid[v] = 0;
        }
    for (int k = 0; k < nz; ++k) {  // and one column whole: the lowest height falls to the floor
        const size_t v = size_t(k) * nx * ny + 2 * nx + 3;
        if (!solid[v]) continue;
        second.push_back(v);
        solid[v] = 0;
    }
    cleared.Clear(first);
    cleared.Clear(second);
    const VoxelGround built(nx, ny, nz, 1.0, -2.0, 0.5, kVoxel, solid);
    std::uniform_real_distribution<double> x(0.5, 1.0 + (nx + 1) * kVoxel),
        y(-2.5, -2.0 + (ny + 1) * kVoxel), z(0.0, 0.5 + (nz + 2) * kVoxel);
    int touching = 0;
    for (int p = 0; p < 20000; ++p) {
        const Eigen::Vector3d at(x(rng), y(rng), z(rng));
        const GroundContact a = cleared.Touch(at, 0.5 * kVoxel), b = built.Touch(at, 0.5 * kVoxel);
        ASSERT_EQ(a.penetration, b.penetration) << "at " << at.transpose();
        ASSERT_EQ(a.normal, b.normal);
        ASSERT_EQ(cleared.Height(at.x(), at.y()), built.Height(at.x(), at.y()));
        touching += a.penetration > 0.0;
    }
    EXPECT_GT(touching, 1000);  // the comparison saw contacts, not only empty space
    EXPECT_EQ(cleared.LowestHeight(), built.LowestHeight());
    EXPECT_DOUBLE_EQ(built.LowestHeight(), 0.5);  // the emptied column: the grid's bottom
    EXPECT_THROW(cleared.Clear({solid.size()}), Error);
}

}  // namespace
}  // namespace strata

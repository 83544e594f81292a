// Voxelisation of lattice-sampled solid particles into an OccupancyGrid.
#include "src/export/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/common/error.h"

namespace strata {

OccupancyGrid VoxelizeParticles(const std::vector<std::array<float, 3>>& points, double spacing) {
    if (!(spacing > 0)) throw Error("VoxelizeParticles", "spacing must be > 0");
    OccupancyGrid g;
    g.voxel = spacing;
    if (points.empty()) return g;

    std::array<double, 3> lo, hi;
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(std::numeric_limits<double>::lowest());
    for (const auto& p : points) {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], static_cast<double>(p[a]));
            hi[a] = std::max(hi[a], static_cast<double>(p[a]));
        }
    }
    // Lattice point m sits at the centre of voxel m + 1 (one voxel of padding below).
    std::array<int, 3> n;
    for (int a = 0; a < 3; ++a) {
        const double cells = std::floor((hi[a] - lo[a]) / spacing + 0.5) + 3.0;
        if (cells > 1 << 20)
            throw Error("VoxelizeParticles", "particle bounds too large for a grid");
        n[a] = static_cast<int>(cells);
    }
    if (static_cast<double>(n[0]) * n[1] * n[2] > 4.0e9) {
        throw Error("VoxelizeParticles", "particle bounds too large for a grid");
    }
    g.nx = n[0];
    g.ny = n[1];
    g.nz = n[2];
    g.originX = lo[0] - 1.5 * spacing;
    g.originY = lo[1] - 1.5 * spacing;
    g.originZ = lo[2] - 1.5 * spacing;
    g.solid.assign(g.Size(), 0);
    const std::array<double, 3> origin{g.originX, g.originY, g.originZ};
    for (const auto& p : points) {
        std::array<int, 3> c;
        for (int a = 0; a < 3; ++a) {
            const int v = static_cast<int>(std::floor((p[a] - origin[a]) / spacing));
            c[a] = std::clamp(v, 1, n[a] - 2);
        }
        g.solid[g.Index(c[0], c[1], c[2])] = 1;
    }
    return g;
}

}  // namespace strata

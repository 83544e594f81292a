// BodyIslands: bodies binned on a grid of cells as wide as the largest sphere; only bodies in
// neighbouring cells can overlap.
#include "src/rigid/body_islands.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace strata {

std::vector<std::vector<size_t>> BodyIslands(const std::vector<BodySphere>& bodies) {
    const size_t n = bodies.size();
    std::vector<size_t> root(n);
    for (size_t b = 0; b < n; ++b) root[b] = b;
    auto find = [&](size_t b) {
        while (root[b] != b) b = root[b] = root[root[b]];
        return b;
    };
    // Two spheres overlap only if their centres are closer than twice the largest reach: with
    // cells that wide they lie in the same or in neighbouring cells.
    double widest = 0.0;
    for (const BodySphere& s : bodies) widest = std::max(widest, s.reach);
    const double cell = std::max(2.0 * widest, 1e-9);
    using Key = std::array<long long, 3>;
    auto keyOf = [&](const Eigen::Vector3d& x) {
        return Key{(long long)std::floor(x.x() / cell), (long long)std::floor(x.y() / cell),
                   (long long)std::floor(x.z() / cell)};
    };
    std::map<Key, std::vector<size_t>> cells;  // each cell's bodies in index order
    for (size_t b = 0; b < n; ++b)
        if (bodies[b].reach >= 0.0) cells[keyOf(bodies[b].centre)].push_back(b);
    for (size_t a = 0; a < n; ++a) {
        if (bodies[a].reach < 0.0) continue;
        const Key k = keyOf(bodies[a].centre);
        for (long long dz = -1; dz <= 1; ++dz)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dx = -1; dx <= 1; ++dx) {
                    const auto it = cells.find({k[0] + dx, k[1] + dy, k[2] + dz});
                    if (it == cells.end()) continue;
                    for (const size_t b : it->second)
                        if (b > a && (bodies[a].centre - bodies[b].centre).norm() <
                                         bodies[a].reach + bodies[b].reach)
                            root[find(b)] = find(a);
                }
    }
    std::vector<std::vector<size_t>> islands;
    std::vector<long> islandOf(n, -1);
    for (size_t b = 0; b < n; ++b) {
        if (bodies[b].reach < 0.0) continue;
        const size_t r = find(b);
        if (islandOf[r] < 0) {
            islandOf[r] = long(islands.size());
            islands.emplace_back();
        }
        islands[size_t(islandOf[r])].push_back(b);
    }
    return islands;
}

}  // namespace strata

// The uniform-recession depth of a rock sampled on a lattice.
#include "src/calibrate/recession_depth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "src/common/error.h"

namespace strata {

RecessionCurve::RecessionCurve(const std::vector<Vec3>& sites, float spacing) : spacing_(spacing) {
    if (sites.empty() || !(spacing > 0.0f))
        throw Error("recession", "a rock needs particles and a positive spacing");
    // The sites on an integer grid with one empty site of margin on every side.
    Vec3 lo = sites[0];
    for (const Vec3& p : sites)
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    std::vector<std::array<int, 3>> cells(sites.size());
    std::array<int, 3> n{0, 0, 0};
    for (size_t i = 0; i < sites.size(); ++i) {
        const Vec3 u = (1.0f / spacing) * (sites[i] - lo);
        cells[i] = {int(std::lround(u.x)) + 1, int(std::lround(u.y)) + 1,
                    int(std::lround(u.z)) + 1};
        for (int a = 0; a < 3; ++a) n[a] = std::max(n[a], cells[i][a] + 2);
    }
    const auto index = [&](int x, int y, int z) { return (size_t(z) * n[1] + y) * n[0] + x; };
    std::vector<char> rock(size_t(n[0]) * n[1] * n[2], 0);
    for (const auto& c : cells) rock[index(c[0], c[1], c[2])] = 1;
    // The sites outside the rock next to it (26 neighbours): the nearest outside site of a rock
    // site is one of them.
    std::vector<std::array<int, 3>> front;
    for (int z = 0; z < n[2]; ++z)
        for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x) {
                if (rock[index(x, y, z)]) continue;
                bool next = false;
                for (int dz = -1; dz <= 1 && !next; ++dz)
                    for (int dy = -1; dy <= 1 && !next; ++dy)
                        for (int dx = -1; dx <= 1 && !next; ++dx) {
                            const int a = x + dx, b = y + dy, c = z + dz;
                            next = a >= 0 && b >= 0 && c >= 0 && a < n[0] && b < n[1] && c < n[2] &&
                                   rock[index(a, b, c)];
                        }
                if (next) front.push_back({x, y, z});
            }
    distance_.resize(cells.size());
    for (size_t i = 0; i < cells.size(); ++i) {
        long best = std::numeric_limits<long>::max();
        for (const auto& f : front) {
            const long dx = f[0] - cells[i][0], dy = f[1] - cells[i][1], dz = f[2] - cells[i][2];
            best = std::min(best, dx * dx + dy * dy + dz * dz);
        }
        distance_[i] = spacing_ * std::sqrt(double(best));
    }
}

RecessionCurve RecessionCurve::OfShape(RockShape shape, int resolution) {
    const float d = 1.0f / float(resolution);
    const int reach = int(std::ceil(1.0f / d)) + 1;  // every shape lies within 0.9 L of its centre
    std::vector<Vec3> sites;
    for (int z = -reach; z < reach; ++z)
        for (int y = -reach; y < reach; ++y)
            for (int x = -reach; x < reach; ++x) {
                const Vec3 u{(float(x) + 0.5f) * d, (float(y) + 0.5f) * d, (float(z) + 0.5f) * d};
                if (InsideRockShape(shape, u)) sites.push_back(u);
            }
    return RecessionCurve(sites, d);
}

double RecessionCurve::FractionAt(double depth) const {
    double gone = 0.0;
    for (double r : distance_) gone += std::clamp((depth - r) / spacing_ + 1.0, 0.0, 1.0);
    return gone / double(distance_.size());
}

double RecessionCurve::DepthAt(double f) const {
    double lo = 0.0, hi = *std::max_element(distance_.begin(), distance_.end());
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (FractionAt(mid) < f ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace strata

// Mesh: bounds, area-weighted vertex normals, signed volume and skirts.
#include "render/mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace strata::render {

void Bounds::Extend(const Vec3& p) {
    for (int i = 0; i < 3; ++i) {
        min[i] = std::min(min[i], p[i]);
        max[i] = std::max(max[i], p[i]);
    }
}

void Bounds::Extend(const Bounds& other) {
    if (other.Empty()) return;
    Extend(other.min);
    Extend(other.max);
}

Vec3 Bounds::Center() const {
    return {0.5f * (min[0] + max[0]), 0.5f * (min[1] + max[1]), 0.5f * (min[2] + max[2])};
}

Vec3 Bounds::Extent() const { return {max[0] - min[0], max[1] - min[1], max[2] - min[2]}; }

Bounds Mesh::ComputeBounds() const {
    Bounds bounds;
    for (const auto& tri : triangles) {
        for (uint32_t v : tri) bounds.Extend(positions[v]);
    }
    return bounds;
}

void ComputeVertexNormals(Mesh& mesh) {
    std::vector<std::array<double, 3>> sum(mesh.positions.size(), {0.0, 0.0, 0.0});
    for (const auto& tri : mesh.triangles) {
        const Vec3& a = mesh.positions[tri[0]];
        const Vec3& b = mesh.positions[tri[1]];
        const Vec3& c = mesh.positions[tri[2]];
        const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
        const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
        // The cross product's length is twice the area: area weighting comes for free.
        const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]};
        for (uint32_t idx : tri) {
            for (int i = 0; i < 3; ++i) sum[idx][i] += n[i];
        }
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t i = 0; i < sum.size(); ++i) {
        const double len =
            std::sqrt(sum[i][0] * sum[i][0] + sum[i][1] * sum[i][1] + sum[i][2] * sum[i][2]);
        mesh.normals[i] =
            len > 0.0 ? Vec3{float(sum[i][0] / len), float(sum[i][1] / len), float(sum[i][2] / len)}
                      : Vec3{0.0f, 0.0f, 1.0f};
    }
}

double SignedVolume(const Mesh& mesh) {
    double volume = 0.0;
    for (const auto& tri : mesh.triangles) {
        const Vec3& a = mesh.positions[tri[0]];
        const Vec3& b = mesh.positions[tri[1]];
        const Vec3& c = mesh.positions[tri[2]];
        volume += (double(a[0]) * (double(b[1]) * c[2] - double(b[2]) * c[1]) -
                   double(a[1]) * (double(b[0]) * c[2] - double(b[2]) * c[0]) +
                   double(a[2]) * (double(b[0]) * c[1] - double(b[1]) * c[0])) /
                  6.0;
    }
    return volume;
}

void AddSkirt(Mesh& mesh, float baseZ) {
    // Directed edges a->b; a boundary edge has no twin b->a. Ordered map: deterministic.
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (const auto& tri : mesh.triangles) {
        for (int k = 0; k < 3; ++k) ++edges[{tri[k], tri[(k + 1) % 3]}];
    }
    const bool colored = mesh.colors.size() == mesh.positions.size();
    if (mesh.normals.size() != mesh.positions.size()) ComputeVertexNormals(mesh);
    // Wall vertices (top copy, base copy) are shared between neighbouring wall quads and
    // get length-weighted average normals, so a staircase outline of nodata cells shades
    // smoothly instead of in bright and dark stripes.
    std::map<uint32_t, uint32_t> wallVertex;  // surface vertex -> its top wall vertex
    std::vector<std::array<double, 3>> normalSum;
    const uint32_t first = uint32_t(mesh.positions.size());
    const auto wallOf = [&](uint32_t v) {
        auto [it, added] = wallVertex.try_emplace(v, uint32_t(mesh.positions.size()));
        if (added) {
            const Vec3 p = mesh.positions[v];
            mesh.positions.insert(mesh.positions.end(), {p, {p[0], p[1], baseZ}});
            if (colored) mesh.colors.insert(mesh.colors.end(), 2, mesh.colors[v]);
            normalSum.push_back({0.0, 0.0, 0.0});
        }
        return it->second;
    };
    for (const auto& [edge, count] : edges) {
        if (count != 1 || edges.count({edge.second, edge.first}) != 0) continue;
        const Vec3 a = mesh.positions[edge.first], b = mesh.positions[edge.second];
        // Counter-clockwise from above: the outside is to the right of a->b.
        const double dx = double(b[0]) - a[0], dy = double(b[1]) - a[1];
        if (dx == 0.0 && dy == 0.0) continue;
        const uint32_t wa = wallOf(edge.first), wb = wallOf(edge.second);
        for (uint32_t w : {wa, wb}) {  // (dy, -dx) has the edge's length: length weighting
            normalSum[(w - first) / 2][0] += dy;
            normalSum[(w - first) / 2][1] -= dx;
        }
        // Seen from outside, a-top, a-base, b-base, b-top is counter-clockwise.
        mesh.triangles.push_back({wa, wa + 1, wb + 1});
        mesh.triangles.push_back({wa, wb + 1, wb});
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t k = 0; k < normalSum.size(); ++k) {
        const double len = std::hypot(normalSum[k][0], normalSum[k][1]);
        const Vec3 n = len > 0.0
                           ? Vec3{float(normalSum[k][0] / len), float(normalSum[k][1] / len), 0.0f}
                           : Vec3{0.0f, 0.0f, 1.0f};
        mesh.normals[first + 2 * k] = n;
        mesh.normals[first + 2 * k + 1] = n;
    }
}

}  // namespace strata::render

// Heightfield -> triangle mesh: valid cells become vertices, squares become one or two triangles.
#include "render/heightfield_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "src/common/error.h"

namespace strata::render {

Mesh MeshFromHeightfield(const Heightfield& terrain, std::vector<size_t>* vertexCells) {
    if (terrain.width < 0 || terrain.height < 0 || terrain.z.size() != terrain.CellCount() ||
        terrain.valid.size() != terrain.CellCount()) {
        throw Error(terrain.sourcePath, "malformed heightfield (size does not match width*height)");
    }
    constexpr uint32_t kNone = UINT32_MAX;
    Mesh mesh;
    if (vertexCells != nullptr) vertexCells->clear();
    std::vector<uint32_t> vertexOf(terrain.CellCount(), kNone);
    for (int row = 0; row < terrain.height; ++row) {
        for (int col = 0; col < terrain.width; ++col) {
            const size_t i = terrain.Index(col, row);
            if (!terrain.valid[i] || !std::isfinite(terrain.z[i])) continue;
            vertexOf[i] = uint32_t(mesh.positions.size());
            if (vertexCells != nullptr) vertexCells->push_back(i);
            mesh.positions.push_back({float(col * terrain.cellSizeX),
                                      float((terrain.height - 1 - row) * terrain.cellSizeY),
                                      terrain.z[i]});
        }
    }
    for (int row = 0; row + 1 < terrain.height; ++row) {
        for (int col = 0; col + 1 < terrain.width; ++col) {
            // Counter-clockwise seen from above (y grows as row shrinks): SW, SE, NE, NW.
            const uint32_t ring[4] = {
                vertexOf[terrain.Index(col, row + 1)], vertexOf[terrain.Index(col + 1, row + 1)],
                vertexOf[terrain.Index(col + 1, row)], vertexOf[terrain.Index(col, row)]};
            int missing = -1, missingCount = 0;
            for (int k = 0; k < 4; ++k) {
                if (ring[k] == kNone) {
                    missing = k;
                    ++missingCount;
                }
            }
            if (missingCount > 1) continue;
            if (missingCount == 1) {
                const uint32_t a = ring[(missing + 1) % 4], b = ring[(missing + 2) % 4],
                               c = ring[(missing + 3) % 4];
                mesh.triangles.push_back({a, b, c});
                continue;
            }
            const auto z = [&](int k) { return mesh.positions[ring[k]][2]; };
            if (std::fabs(z(0) - z(2)) <= std::fabs(z(1) - z(3))) {  // SW-NE diagonal
                mesh.triangles.push_back({ring[0], ring[1], ring[2]});
                mesh.triangles.push_back({ring[0], ring[2], ring[3]});
            } else {  // SE-NW diagonal
                mesh.triangles.push_back({ring[0], ring[1], ring[3]});
                mesh.triangles.push_back({ring[1], ring[2], ring[3]});
            }
        }
    }
    ComputeVertexNormals(mesh);
    return mesh;
}

std::pair<float, float> HeightRange(const Heightfield& terrain) {
    bool any = false;
    float lo = 0.0f, hi = 0.0f;
    for (size_t i = 0; i < terrain.CellCount() && i < terrain.z.size(); ++i) {
        if (!terrain.valid[i] || !std::isfinite(terrain.z[i])) continue;
        lo = any ? std::min(lo, terrain.z[i]) : terrain.z[i];
        hi = any ? std::max(hi, terrain.z[i]) : terrain.z[i];
        any = true;
    }
    return {lo, hi};
}

float SkirtBase(float zMin, float zMax) { return zMin - std::max(0.1f * (zMax - zMin), 1.0f); }

}  // namespace strata::render

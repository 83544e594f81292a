// Mesh: an indexed triangle mesh with per-vertex normals (and optional colours) plus bounds.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cuda/platform.h"
#include "render/image.h"

namespace strata::render {

/// An axis-aligned box; empty until extended.
struct Bounds {
    Vec3 min{1e30f, 1e30f, 1e30f};
    Vec3 max{-1e30f, -1e30f, -1e30f};

    bool Empty() const { return min[0] > max[0]; }
    void Extend(const Vec3& p);
    void Extend(const Bounds& other);
    Vec3 Center() const;
    Vec3 Extent() const;
};

/// Triangles in local metres (z up). `normals` has one unit normal per vertex; `colors` is
/// either empty (colour comes from a ColorVolume or grey) or one colour per vertex.
struct Mesh {
    std::vector<Vec3> positions;
    std::vector<Vec3> normals;
    std::vector<Color3> colors;
    std::vector<std::array<uint32_t, 3>> triangles;

    bool Empty() const { return triangles.empty(); }
    /// Bounds of the vertices referenced by triangles.
    Bounds ComputeBounds() const;
};

/// Sets `mesh.normals` to area-weighted averages of the adjacent triangle normals
/// (counter-clockwise winding faces outward).
void ComputeVertexNormals(Mesh& mesh);

/// Signed volume enclosed by the mesh (positive when a closed mesh winds outward).
double SignedVolume(const Mesh& mesh);

/// Adds vertical walls from every boundary edge (an edge of exactly one triangle: the grid
/// border and the rims of nodata holes) down to z = baseZ, so a heightfield reads as a solid
/// block and nothing below its surface shows through. Walls get their own vertices (shared
/// along the outline, with averaged horizontal outward normals); existing vertices keep
/// their indices.
void AddSkirt(Mesh& mesh, float baseZ);

}  // namespace strata::render

// Heightfield -> triangle mesh in local coordinates, leaving out triangles touching nodata.
#pragma once

#include <utility>
#include <vector>

#include "render/mesh.h"
#include "src/terrain/heightfield.h"

namespace strata::render {

/// One vertex per valid cell at x = col*cellSizeX, y = (height-1-row)*cellSizeY, z = height;
/// two triangles per grid square whose four cells are valid (split along the diagonal with
/// the smaller height difference), one triangle where exactly three are valid, none
/// otherwise. Winding is counter-clockwise seen from above; normals are area-weighted.
/// If `vertexCells` is given it receives, per vertex, the index of its cell (Heightfield::Index).
Mesh MeshFromHeightfield(const Heightfield& terrain, std::vector<size_t>* vertexCells = nullptr);

/// The lowest and highest valid height ({0, 0} when no cell is valid).
std::pair<float, float> HeightRange(const Heightfield& terrain);

/// Where a skirt (AddSkirt) under heights [zMin, zMax] should end: 10% of the relief, and at
/// least 1 m, below zMin.
float SkirtBase(float zMin, float zMax);

}  // namespace strata::render

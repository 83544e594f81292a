// OpenVDB level set -> triangle mesh (volumeToMesh), so arches and overhangs can be drawn.
#pragma once

#include <openvdb/openvdb.h>

#include <string>

#include "render/mesh.h"

namespace strata::render {

/// Extracts the zero isosurface of a level set (negative inside) in the grid's world space,
/// which must be the local terrain frame (metres, z up). Quads are split into triangles and
/// the winding is made to face outward. Throws strata::Error for a null grid.
Mesh MeshFromLevelSet(openvdb::FloatGrid::ConstPtr grid, double isovalue = 0.0,
                      double adaptivity = 0.0);

/// Reads float grid `gridName` from the .vdb file `path` (strata writes its solid as "solid").
/// Throws strata::Error naming the file when it, or the grid, cannot be read.
openvdb::FloatGrid::ConstPtr ReadLevelSet(const std::string& path,
                                          const std::string& gridName = "solid");

/// ReadLevelSet + MeshFromLevelSet.
Mesh MeshFromVdbFile(const std::string& path, const std::string& gridName = "solid");

}  // namespace strata::render

// OpenVDB level sets of the eroded solid (and optionally the fluid), built in memory, and their
// atomic .vdb file.
#pragma once

#include <openvdb/openvdb.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "src/export/occupancy_grid.h"

namespace strata {

/// Options of SolidLevelSet.
struct VdbExportOptions {
    /// Level-set voxel size in metres; 0 = spacing / 2. Rounded so that spacing / voxel is an
    /// integer between 1 and 8.
    double voxel = 0;
    /// Half width of the narrow band in voxels (rounded up, at least 1).
    double halfBandVoxels = 3.0;
    /// Extra string metadata stored on every grid (e.g. "crs_wkt", "origin_x"); a key equal to
    /// one of the built-in ones ("units", "description") replaces it.
    std::map<std::string, std::string> metadata;
};

/// The rock of `solid` as a narrow-band level set grid named "solid" (float, metres, class level
/// set, negative inside, world space = `solid`'s frame, local metres), with the surface on the
/// boundary of the rock voxels: half a voxel of `solid` outside their centres. Throws
/// strata::Error(where) for a solid without rock or bad options.
openvdb::FloatGrid::Ptr SolidLevelSet(const OccupancyGrid& solid, const VdbExportOptions& opts,
                                      const std::string& where);

/// Writes `grids` to the .vdb file `path` atomically (a temporary file in the same directory,
/// checked to read back whole, then renamed), the same grids giving the same bytes. Throws
/// strata::Error naming `path` on a failed write.
void WriteVdb(const std::string& path, const openvdb::GridCPtrVec& grids);

}  // namespace strata

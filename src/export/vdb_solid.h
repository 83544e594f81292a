// OpenVDB export of the eroded solid (and optionally the fluid) as narrow-band level sets.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace strata {

/// Options of WriteSolidVdb.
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

/// Writes the solid as a narrow-band level set grid named "solid" (float, metres, class level set,
/// negative inside, world space = local metres), with the surface half a spacing outside the
/// particle centres, and, when `fluidPoints` is non-null and non-empty, the fluid particles as a
/// second level set grid named "fluid". `solidPoints` lie on a lattice of `spacing` (snapped to the
/// lattice through the first point). The write is atomic (a temporary file in the same directory,
/// then rename). Throws strata::Error naming `path` on bad input or a failed write.
void WriteSolidVdb(const std::string& path, const std::vector<std::array<float, 3>>& solidPoints,
                   double spacing, const std::vector<std::array<float, 3>>* fluidPoints,
                   const VdbExportOptions& opts);

}  // namespace strata

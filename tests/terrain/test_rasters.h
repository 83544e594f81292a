// Test helpers: GDAL-made input rasters (and the per-test temporary directory they go to).
#pragma once

#include <gdal.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tests/common/temp_dir.h"

namespace strata::test {

/// What MakeRaster writes: `bands` bands of width x height samples (band b holds values + b).
struct RasterSpec {
    int width = 4;
    int height = 3;
    GDALDataType type = GDT_Float32;
    std::vector<double> values;  ///< row-major, width*height
    std::optional<std::array<double, 6>> geotransform;
    std::string srs;  ///< e.g. "EPSG:32632"; empty = none
    std::optional<double> nodata;
    int bands = 1;
    std::vector<std::string> creationOptions;
};

/// Writes `spec` with the GDAL driver `driver` (CreateCopy from MEM); fails the test on error.
void MakeRaster(const std::string& path, const std::string& driver, const RasterSpec& spec);

/// Band `band` of `path` as doubles (GDAL's own reading, for independent comparisons).
std::vector<double> ReadBand(const std::string& path, int band = 1);

/// Band 1 of `path` as float32 samples.
std::vector<float> ReadBandFloat32(const std::string& path);

/// The six geotransform coefficients of `path`.
std::array<double, 6> ReadGeotransform(const std::string& path);

/// A file of terrains/.
std::string TerrainPath(const std::string& name);

}  // namespace strata::test

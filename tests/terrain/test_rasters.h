// Test helpers: a per-test temporary directory and GDAL-made input rasters.
#pragma once

#include <gdal.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace strata::test {

/// A fresh directory under std::filesystem::temp_directory_path(), removed with its contents.
class TempDir {
  public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    /// The path of `name` inside the directory.
    std::string File(const std::string& name) const { return (path_ / name).string(); }
    /// The names of the files in the directory, sorted.
    std::vector<std::string> Names() const;

  private:
    std::filesystem::path path_;
};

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

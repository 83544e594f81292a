// Heightfield: a georeferenced float grid of terrain heights with a validity mask.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace strata {

/// A write's progress: called with the fraction of it done (0..1); returning false cancels the
/// write, which then throws strata::Error.
using WriteProgressFn = std::function<bool(double)>;

/// GDAL-style georeferencing carried unchanged from input to output.
struct GeoReference {
    /// GDAL geotransform: x = gt[0] + col*gt[1] + row*gt[2], y = gt[3] + col*gt[4] + row*gt[5].
    std::array<double, 6> geotransform{0.0, 1.0, 0.0, 0.0, 0.0, -1.0};
    bool hasGeotransform = false;
    std::string crsWkt;       ///< empty when the raster has no CRS
    bool geographic = false;  ///< CRS units are degrees
};

/// Why cells were masked out (valid = 0) when the heightfield was read.
struct MaskedCellCounts {
    size_t nodata = 0;     ///< the raster's nodata value or mask
    size_t notFinite = 0;  ///< NaN or infinite
    size_t absurd = 0;     ///< |z| above the reader's absurd-height limit
};

/// Heights in metres on a regular grid. Row 0 is the first raster row (north for north-up
/// rasters), as GDAL stores it. Local simulation coordinates are x = col * cellSizeX,
/// y = (height - 1 - row) * cellSizeY, relative to the grid's own lower-left cell centre, so
/// UTM-sized georeferenced coordinates never enter float arithmetic.
struct Heightfield {
    int width = 0;
    int height = 0;
    std::vector<float> z;        ///< width*height heights, row-major
    std::vector<uint8_t> valid;  ///< 1 = a real height, 0 = nodata/NaN/absurd (never sampled)
    double cellSizeX = 1.0;      ///< metres per column
    double cellSizeY = 1.0;      ///< metres per row (positive)
    GeoReference geo;
    std::optional<double> nodata;  ///< the input's nodata value, written back unchanged
    std::string sourcePath;        ///< for messages; empty for generated terrains
    std::string sourceDataType;    ///< GDAL data type name of the source band ("Float32", ...)
    MaskedCellCounts masked;       ///< reasons for the invalid cells, as found by the reader

    size_t Index(int col, int row) const { return size_t(row) * size_t(width) + size_t(col); }
    float At(int col, int row) const { return z[Index(col, row)]; }
    bool IsValid(int col, int row) const { return valid[Index(col, row)] != 0; }
    size_t CellCount() const { return size_t(width) * size_t(height); }
};

}  // namespace strata

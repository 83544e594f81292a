// Heightfield import/export through GDAL (and raw .r16/.r32): georeferenced, masked, atomic.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "src/terrain/heightfield.h"

namespace strata {

/// How ReadHeightfield reads a raster.
struct HeightfieldReadOptions {
    int band = 1;                                  ///< 1-based band number
    std::optional<std::array<int, 4>> srcWin;      ///< -srcwin xoff yoff xsize ysize (pixels)
    std::optional<std::array<double, 4>> projWin;  ///< -projwin ulx uly lrx lry (georeferenced)
    /// 8/16-bit unsigned rasters (PNG, which has no vertical units, and other integer rasters
    /// without units): height = min + v / vmax * (max - min). Required for PNG.
    std::optional<std::pair<double, double>> verticalRange;
    int rawWidth = 0, rawHeight = 0;  ///< required for .r16 / .r32 raw files
    double rawCellSize = 1.0;         ///< metres per cell for raw files
    /// Metres per degree of latitude for a geographic CRS (a degree of longitude is this times
    /// cos(centre latitude)); else computed on the CRS ellipsoid at the raster centre.
    std::optional<double> metresPerDegree;
    /// Metres per cell for rasters without a geotransform (a PNG without world file); default 1.
    std::optional<double> cellSize;
    double absurdHeight = 20000.0;  ///< |z| above this (m) is treated as invalid and counted
};

/// Reads one band of any GDAL raster (or a raw .r16/.r32 file) as a heightfield. Nodata, NaN and
/// absurd heights are masked out and counted in Heightfield::masked, keeping their raw value.
/// Throws strata::Error whose where() is the path.
Heightfield ReadHeightfield(const std::string& path, const HeightfieldReadOptions& = {});

/// How WriteHeightfield writes a raster.
struct HeightfieldWriteOptions {
    std::string format;  ///< GDAL driver short name; "" = from the extension, default GTiff
    std::vector<std::string> creationOptions;  ///< NAME=VALUE, over the GTiff defaults
    /// Range for integer outputs (16-bit PNG, .r16); else the data min/max.
    std::optional<std::pair<double, double>> range;
    /// GDAL's progress of the write (none for raw .r16/.r32 files); empty: none asked for.
    WriteProgressFn progress;
};

/// What WriteHeightfield wrote.
struct HeightfieldWriteReport {
    std::string format;  ///< driver short name, or "r16" / "r32"
    bool quantised =
        false;  ///< integer output: read back with verticalRange = (rangeMin, rangeMax)
    double rangeMin = 0, rangeMax = 0;
    std::string path;
    std::optional<double> nodata;  ///< nodata value written (0 for quantised outputs with holes)
    size_t clampedCells = 0;       ///< quantised cells outside the range, clamped into it
};

/// Writes hf atomically (with sidecars) as a 32-bit float GeoTIFF (DEFLATE, PREDICTOR=3,
/// TILED) or any GDAL format; formats without Float32 are quantised to UInt16 (or Byte).
/// Keeps size, geotransform, CRS and nodata; refuses to overwrite hf.sourcePath.
HeightfieldWriteReport WriteHeightfield(const Heightfield& hf, const std::string& path,
                                        const HeightfieldWriteOptions& = {});

/// Throws strata::Error(path) when WriteHeightfield could not write `path` with `options` (no
/// such format, a format that cannot write rasters, creation options it rejects): checked
/// before a run, so a run that would fail at the end fails in its first second.
void CheckHeightfieldOutput(const std::string& path, const HeightfieldWriteOptions& options);

/// A float mask with the heightfield's georeferencing (GeoTIFF, DEFLATE), nodata where !hf.valid,
/// reporting GDAL's progress of the write to `progress` when given.
void WriteFloatMask(const Heightfield& like, const std::vector<float>& values,
                    const std::string& path, float nodata = -9999.0f,
                    const WriteProgressFn& progress = {});

}  // namespace strata

// Raw .r16/.r32 heightfields plus the GDAL-free height masking and quantisation helpers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "src/terrain/heightfield.h"

namespace strata {

/// A (min, max) height range in metres.
using HeightRange = std::pair<double, double>;

/// True when `path` names a headerless heightfield (.r16 or .r32, any case).
bool IsRawHeightfieldPath(const std::string& path);
/// True for a .r16 path, false for .r32; throws strata::Error(path) for anything else.
bool IsR16(const std::string& path);

/// Reads a headerless little-endian .r16 (uint16: height = min + v / 65535 * (max - min), so
/// `verticalRange` is required) or .r32 (float32 metres) file of width x height cells, row 0
/// first; verticalRange is an error for .r32. NaN and |z| > absurdHeight cells are masked out.
/// Throws strata::Error(path).
Heightfield ReadRawHeightfield(const std::string& path, int width, int height, double cellSize,
                               std::optional<HeightRange> verticalRange = {},
                               double absurdHeight = 20000.0);

/// ReadRawHeightfield on the file's bytes, already in memory: `path` names the format (.r16 or
/// .r32) and the file in errors; a size other than width x height samples is an error.
Heightfield DecodeRawHeightfield(std::string_view bytes, const std::string& path, int width,
                                 int height, double cellSize,
                                 std::optional<HeightRange> verticalRange = {},
                                 double absurdHeight = 20000.0);

/// Writes a .r16 (quantised over `range`, else over the data range as ResolveQuantisationRange
/// gives it; invalid cells are 0) or .r32 (invalid cells NaN) file atomically. Refuses to
/// overwrite hf.sourcePath. Throws strata::Error(path).
void WriteRawHeightfield(const Heightfield& hf, const std::string& path,
                         std::optional<HeightRange> range = {});

/// Turns raw samples in hf.z into heights, z = raw * scale + offset, for the cells still valid;
/// cells whose height is NaN/infinite or above absurdHeight in magnitude are masked out and
/// counted in hf.masked. Masked cells keep their raw value. Throws strata::Error(hf.sourcePath)
/// when no valid cell is left.
void ConvertAndMaskHeights(Heightfield& hf, double scale, double offset, double absurdHeight);

/// Throws strata::Error(where) unless 0 < cellSize <= 100 km; `field` names the setting.
void CheckCellSize(double cellSize, const std::string& field, const std::string& where);

/// Throws strata::Error(where) unless min < max, both finite; `field` names the setting.
void CheckHeightRange(const HeightRange& range, const std::string& field, const std::string& where);

/// Throws strata::Error(where) unless hf has a positive size and z/valid hold width*height cells.
void CheckHeightfieldShape(const Heightfield& hf, const std::string& where);

/// (min, max) of the valid heights; throws strata::Error(where) when there is no valid cell.
HeightRange ValidHeightRange(const Heightfield& hf, const std::string& where);

/// The range an integer output 0..maxValue is quantised over and read back with (height = min +
/// v / maxValue * (max - min)). A given range is checked and kept; otherwise the valid data
/// range, widened below by one step when there are invalid cells so that 0 stays free for them.
/// Throws strata::Error(where) for an empty range or a heightfield without valid cells.
HeightRange ResolveQuantisationRange(const Heightfield& hf, std::optional<HeightRange> range,
                                     unsigned maxValue, const std::string& where);

/// Integer samples 0..maxValue over `range` (from ResolveQuantisationRange). Where hf has
/// invalid cells they are 0 and valid cells are at least 1. `clamped` counts the valid cells
/// that had to be clamped into 0..maxValue (1..maxValue where 0 is kept for invalid cells).
std::vector<uint16_t> QuantiseHeights(const Heightfield& hf, HeightRange range, unsigned maxValue,
                                      size_t* clamped = nullptr);

}  // namespace strata

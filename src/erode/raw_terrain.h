// Raw .r16 / .r32 inputs of `strata erode` and `strata info`: headerless, so the preset's
// [input] keys give their size and spacing; read the same way in the full and the core-only
// build (no GDAL needed).
#pragma once

#include <string>

#include "src/scene/scene_config.h"
#include "src/terrain/heightfield.h"
#include "src/terrain/raw_heightfield.h"  // IsRawHeightfieldPath

namespace strata {

/// Reads the raw heightfield at `path` with input.raw_width x input.raw_height cells of
/// input.cell_size metres (row 0 first, little-endian; .r16 over input.vertical_min..max). A
/// missing size or range is a UsageError naming the key; `windowed` (a -srcwin / -projwin was
/// given) is a UsageError too. Throws strata::Error(path) for a file of the wrong size.
Heightfield ReadRawTerrain(const std::string& path, const InputSettings& input, bool windowed);

}  // namespace strata

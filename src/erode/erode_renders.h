// The documented set of PNGs `strata erode --render DIR` writes (full build only).
#pragma once

#include <openvdb/openvdb.h>

#include <optional>
#include <string>
#include <vector>

#include "render/color_volume.h"
#include "src/terrain/heightfield.h"

namespace strata {

struct ErodeRenderInputs {
    const Heightfield* before = nullptr;
    const Heightfield* after = nullptr;
    std::vector<float> dissolvedThickness;  ///< per input cell: rock dissolved in the column (m)
    render::ColorFn strataColour;           ///< layer colour at a 3-D point
    openvdb::FloatGrid::ConstPtr solid;     ///< the eroded solid's level set (null: no render)
    std::optional<double> waterLevel;       ///< the still water drawn; none for a river
    bool waterIsLake = false;               ///< a lake: its surface only, no sea box
};

/// Writes DIR/after.png, before_after.png, hillshade.png, dissolved.png (rock dissolved per
/// column, undercuts included, with a colour scale) and, with a solid,
/// solid.png (the solid's mesh: arches and overhangs). Appends each path to `written`.
void WriteErodeRenders(const std::string& dir, const ErodeRenderInputs& in,
                       std::vector<std::string>& written);

}  // namespace strata

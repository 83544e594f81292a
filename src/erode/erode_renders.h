// The documented set of PNGs `strata erode --render DIR` writes (full build only).
#pragma once

#include <openvdb/openvdb.h>

#include <optional>
#include <string>
#include <vector>

#include "render/color_volume.h"
#include "render/draw.h"
#include "src/scene/scene_config.h"
#include "src/terrain/heightfield.h"

namespace strata {

struct ErodeRenderInputs {
    const Heightfield* before = nullptr;
    const Heightfield* after = nullptr;
    std::vector<float> dissolvedThickness;  ///< per input cell: rock dissolved in the column (m)
    render::ColorFn strataColour;           ///< layer colour at a 3-D point
    openvdb::FloatGrid::ConstPtr solid;     ///< the eroded solid's level set (null: no render)
    std::optional<render::Water> water;     ///< the still water drawn (StillWaterDrawn)
};

/// The still water a render of this scene draws: the sea as a box up to water.level, a lake as
/// its surface only; none for a river (its water is not one level).
std::optional<render::Water> StillWaterDrawn(const SceneConfig& config);

/// Writes DIR/after.png, before_after.png, hillshade.png, dissolved.png (rock dissolved per
/// column, undercuts included, with a colour scale) and, with a solid,
/// solid.png (the solid's mesh: arches and overhangs). Appends each path to `written`.
void WriteErodeRenders(const std::string& dir, const ErodeRenderInputs& in,
                       std::vector<std::string>& written);

}  // namespace strata

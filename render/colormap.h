// Colour maps: perceptual viridis/magma (matplotlib's tables) and the default elevation ramp.
#pragma once

#include "render/image.h"

namespace strata::render {

/// The perceptually uniform maps the depth view can use.
enum class Colormap { kViridis, kMagma };

/// The colour of `t` in [0, 1] (clamped) on `map`; NaN gives mid grey.
Color3 MapColor(Colormap map, double t);

/// The default terrain colouring: a hypsometric ramp (green lowland, ochre, brown, grey rock,
/// white top) of `t` in [0, 1] (clamped).
Color3 ElevationRamp(double t);

}  // namespace strata::render

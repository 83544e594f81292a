// Colour-scale bar: a vertical colormap strip with "nice" ticks and bitmap-font labels.
#pragma once

#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/image.h"

namespace strata::render {

/// Tick values inside [lo, hi] at a step of 1, 2 or 5 x 10^k giving about `target` ticks.
std::vector<double> NiceTicks(double lo, double hi, int target = 5);

/// `value` with as many decimals as the tick step needs ("0", "2.5", "-0.05").
std::string FormatTick(double value, double step);

/// Width in pixels a scale bar for [lo, hi] with `title` needs at text scale `textScale`.
int ScaleBarWidth(double lo, double hi, const std::string& title, int textScale = 1);

/// Draws the title, the strip (lo at the bottom, hi at the top), ticks and labels into the
/// rectangle (x, y, w, h) of `image`, in `ink` on whatever is there.
void DrawScaleBar(Image& image, int x, int y, int w, int h, Colormap map, double lo, double hi,
                  const std::string& title, int textScale = 1, Rgba8 ink = {20, 20, 20, 255});

}  // namespace strata::render

// A tiny built-in 5x7 bitmap font (digits, capitals, a few signs) for labels and scale ticks.
#pragma once

#include <string>

#include "render/image.h"

namespace strata::render {

/// Glyph cell size in font pixels: 5x7 glyphs on a 6-pixel advance, 8-pixel line.
inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

/// Width in image pixels of `text` drawn at `scale` (no trailing gap).
int TextWidth(const std::string& text, int scale = 1);

/// Draws `text` with its top-left corner at (x, y), each font pixel a scale x scale block.
/// Lower-case letters are drawn as capitals; unknown characters as '?'. Clipped to the image.
void DrawText(Image& image, int x, int y, const std::string& text, Rgba8 color, int scale = 1);

}  // namespace strata::render

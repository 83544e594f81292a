// PNG files: 8-bit RGB/RGBA writing (atomic: temp file + rename) and reading with libpng.
// (16-bit heightfield PNGs are read through GDAL: src/terrain/gdal_heightfield.h.)
#pragma once

#include <string>

#include "render/image.h"

namespace strata::render {

/// Channels stored in a written PNG.
enum class PngChannels { kRgb, kRgba };

/// Writes `image` as an 8-bit PNG. The file is written to a temporary file in the same
/// directory and renamed over `path`, so readers never see a half-written image.
/// Throws strata::Error (where = path) on failure.
void WritePng(const std::string& path, const Image& image,
              PngChannels channels = PngChannels::kRgb);

/// Reads any PNG (gray, palette, RGB, RGBA, 8 or 16 bit) as 8-bit RGBA: 16-bit samples are
/// rounded to 8 bits, and a file tagged with another gamma (gAMA) is converted to sRGB.
/// Throws strata::Error (where = path) on failure.
Image ReadPng(const std::string& path);

}  // namespace strata::render

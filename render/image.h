// Image: an 8-bit RGBA raster (row 0 at the top) with the few pixel operations the views need.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace strata::render {

/// A linear RGB colour, components in [0, 1].
using Color3 = std::array<float, 3>;
/// An 8-bit RGBA pixel value.
using Rgba8 = std::array<uint8_t, 4>;

/// Converts a [0, 1] colour to 8-bit RGBA (alpha 255), rounding to nearest.
Rgba8 ToRgba8(const Color3& color);

/// 8-bit RGBA pixels, row-major, row 0 is the top row of the picture.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;  ///< width*height*4 bytes

    Image() = default;
    /// An image of the given size filled with one colour.
    Image(int width, int height, Rgba8 fill = {0, 0, 0, 255});

    bool Empty() const { return width <= 0 || height <= 0; }
    uint8_t* Pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const uint8_t* Pixel(int x, int y) const {
        return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
    }
    bool operator==(const Image&) const = default;
};

/// Fills the rectangle [x, x+w) x [y, y+h), clipped to the image.
void FillRect(Image& image, int x, int y, int w, int h, Rgba8 color);

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped to `dst`.
void Blit(const Image& src, Image& dst, int x, int y);

/// Box-filters `src` down by an integer factor (width and height must be multiples of it).
Image Downsample(const Image& src, int factor);

}  // namespace strata::render

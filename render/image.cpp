// Image: pixel fills, copies and the box-filter downsample used for supersampled renders.
#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace strata::render {

Rgba8 ToRgba8(const Color3& color) {
    Rgba8 out{0, 0, 0, 255};
    for (int c = 0; c < 3; ++c) {
        out[c] = uint8_t(std::lround(std::clamp(color[c], 0.0f, 1.0f) * 255.0f));
    }
    return out;
}

Image::Image(int w, int h, Rgba8 fill) : width(w), height(h) {
    rgba.resize(size_t(std::max(w, 0)) * size_t(std::max(h, 0)) * 4);
    for (size_t i = 0; i < rgba.size(); i += 4) std::copy(fill.begin(), fill.end(), &rgba[i]);
}

void FillRect(Image& image, int x, int y, int w, int h, Rgba8 color) {
    const int x0 = std::max(x, 0), x1 = std::min(x + w, image.width);
    const int y0 = std::max(y, 0), y1 = std::min(y + h, image.height);
    for (int row = y0; row < y1; ++row) {
        for (int col = x0; col < x1; ++col)
            std::copy(color.begin(), color.end(), image.Pixel(col, row));
    }
}

void Blit(const Image& src, Image& dst, int x, int y) {
    const int x0 = std::max(x, 0), x1 = std::min(x + src.width, dst.width);
    if (x1 <= x0) return;
    for (int row = std::max(y, 0); row < std::min(y + src.height, dst.height); ++row) {
        const uint8_t* from = src.Pixel(x0 - x, row - y);
        std::copy(from, from + size_t(x1 - x0) * 4, dst.Pixel(x0, row));
    }
}

Image Downsample(const Image& src, int factor) {
    if (factor <= 1) return src;
    if (src.width % factor != 0 || src.height % factor != 0) {
        throw std::invalid_argument("Downsample: size is not a multiple of the factor");
    }
    Image out(src.width / factor, src.height / factor);
    const int n = factor * factor;
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            int sum[4] = {0, 0, 0, 0};
            for (int dy = 0; dy < factor; ++dy) {
                const uint8_t* p = src.Pixel(x * factor, y * factor + dy);
                for (int dx = 0; dx < factor; ++dx, p += 4) {
                    for (int c = 0; c < 4; ++c) sum[c] += p[c];
                }
            }
            uint8_t* q = out.Pixel(x, y);
            for (int c = 0; c < 4; ++c) q[c] = uint8_t((sum[c] + n / 2) / n);
        }
    }
    return out;
}

}  // namespace strata::render

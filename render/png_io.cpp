// PNG files through libpng's simplified API (png_image_*: no setjmp/longjmp in strata), written
// through the atomic writer.
#include "render/png_io.h"

#include <png.h>

#include <cstring>
#include <vector>

#include "src/common/atomic_file.h"
#include "src/common/error.h"

namespace strata::render {
namespace {

/// A png_image for `width` x `height` pixels of `format`.
png_image PngImage(png_uint_32 width, png_uint_32 height, png_uint_32 format) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = width;
    png.height = height;
    png.format = format;
    return png;
}

/// The RGB bytes of `image` (its alpha dropped), row-major.
std::vector<uint8_t> RgbBytes(const Image& image) {
    const size_t pixels = size_t(image.width) * size_t(image.height);
    std::vector<uint8_t> rgb(pixels * 3);
    for (size_t i = 0; i < pixels; ++i) std::memcpy(&rgb[i * 3], &image.rgba[i * 4], 3);
    return rgb;
}

}  // namespace

void WritePng(const std::string& path, const Image& image, PngChannels channels) {
    if (image.Empty() || image.rgba.size() != size_t(image.width) * size_t(image.height) * 4) {
        throw Error(path, "cannot write an empty or malformed image");
    }
    const bool alpha = channels == PngChannels::kRgba;
    const std::vector<uint8_t> rgb = alpha ? std::vector<uint8_t>() : RgbBytes(image);
    png_image png = PngImage(png_uint_32(image.width), png_uint_32(image.height),
                             alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB);
    // png_image writes an sRGB chunk (the pixels are sRGB-encoded display values); the image
    // data and every other chunk are byte for byte those of the earlier png_write_png writer.
    AtomicOutput output(path);
    if (!png_image_write_to_file(&png, output.TempPath().c_str(), /*convert_to_8bit=*/0,
                                 alpha ? image.rgba.data() : rgb.data(), /*row_stride=*/0,
                                 /*colormap=*/nullptr)) {
        throw Error(path, std::string("PNG encoding failed: ") + png.message);
    }
    output.Commit();
}

Image ReadPng(const std::string& path) {
    png_image png = PngImage(0, 0, 0);
    if (!png_image_begin_read_from_file(&png, path.c_str())) {
        throw Error(path, std::string("cannot read as PNG: ") + png.message);
    }
    png.format = PNG_FORMAT_RGBA;
    // Untagged 16-bit samples are scaled to 8 bits like sRGB ones, not treated as linear light.
    png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
    Image image(int(png.width), int(png.height));
    if (!png_image_finish_read(&png, /*background=*/nullptr, image.rgba.data(), /*row_stride=*/0,
                               /*colormap=*/nullptr)) {
        throw Error(path, std::string("PNG decoding failed: ") + png.message);
    }
    return image;
}

}  // namespace strata::render

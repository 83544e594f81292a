// PNG files through libpng; libpng errors longjmp into small C-style helpers and become Errors.
#include "render/png_io.h"

#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "src/common/error.h"

namespace strata::render {
namespace {

struct PngErrorSink {
    char message[256] = "unknown libpng error";
};

void OnPngError(png_structp png, png_const_charp message) {
    auto* sink = static_cast<PngErrorSink*>(png_get_error_ptr(png));
    std::snprintf(sink->message, sizeof(sink->message), "%s", message);
    png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

// Encodes `image` into `file`; returns false with sink->message set on a libpng error.
// Everything with a destructor is constructed before setjmp, as longjmp requires.
bool EncodePng(FILE* file, const Image& image, bool alpha, PngErrorSink* sink) {
    std::vector<png_bytep> rows(size_t(image.height));
    std::vector<uint8_t> rgb;
    if (!alpha) {
        rgb.resize(size_t(image.width) * size_t(image.height) * 3);
        for (size_t i = 0, n = size_t(image.width) * size_t(image.height); i < n; ++i) {
            std::memcpy(&rgb[i * 3], &image.rgba[i * 4], 3);
        }
    }
    const size_t stride = size_t(image.width) * (alpha ? 4 : 3);
    uint8_t* base = alpha ? const_cast<uint8_t*>(image.rgba.data()) : rgb.data();
    for (int y = 0; y < image.height; ++y) rows[size_t(y)] = base + size_t(y) * stride;

    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, OnPngError, OnPngWarning);
    if (png == nullptr) return false;
    png_infop info = png_create_info_struct(png);
    if (info == nullptr || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
                 alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_rows(png, info, rows.data());
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

// Decodes `file` into `out` as RGBA8; returns false with sink->message set on a libpng error.
bool DecodePng(FILE* file, Image* out, PngErrorSink* sink) {
    std::vector<png_bytep> rows;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, sink, OnPngError, OnPngWarning);
    if (png == nullptr) return false;
    png_infop info = png_create_info_struct(png);
    if (info == nullptr || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, file);
    png_read_info(png, info);
    png_set_expand(png);  // palette -> RGB, gray < 8 bit -> 8 bit, tRNS -> alpha
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    const png_uint_32 width = png_get_image_width(png, info);
    const png_uint_32 height = png_get_image_height(png, info);
    if (png_get_rowbytes(png, info) != size_t(width) * 4) png_error(png, "unexpected row size");
    out->width = int(width);
    out->height = int(height);
    out->rgba.assign(size_t(width) * size_t(height) * 4, 0);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) rows[y] = &out->rgba[size_t(y) * width * 4];
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

}  // namespace

void WritePng(const std::string& path, const Image& image, PngChannels channels) {
    if (image.Empty() || image.rgba.size() != size_t(image.width) * size_t(image.height) * 4) {
        throw Error(path, "cannot write an empty or malformed image");
    }
    const std::filesystem::path target(path);
    std::filesystem::path dir = target.parent_path();
    if (dir.empty()) dir = ".";
    std::string name = target.filename().string();
    name.insert(name.begin(), '.');
    name += ".tmpXXXXXX";
    std::string temp = (dir / name).string();
    const int fd = mkstemp(temp.data());
    if (fd < 0)
        throw Error(path, std::string("cannot create temporary file: ") + std::strerror(errno));
    fchmod(fd, 0644);
    FILE* file = fdopen(fd, "wb");
    if (file == nullptr) {
        close(fd);
        unlink(temp.c_str());
        throw Error(path, "cannot open temporary file");
    }
    PngErrorSink sink;
    bool ok = EncodePng(file, image, channels == PngChannels::kRgba, &sink);
    std::string why = ok ? "" : std::string("PNG encoding failed: ") + sink.message;
    if (ok && (std::fflush(file) != 0 || fsync(fileno(file)) != 0)) {
        ok = false;
        why = std::string("write failed: ") + std::strerror(errno);
    }
    if (std::fclose(file) != 0 && ok) {
        ok = false;
        why = std::string("write failed: ") + std::strerror(errno);
    }
    if (ok && std::rename(temp.c_str(), path.c_str()) != 0) {
        ok = false;
        why = std::string("cannot rename temporary file: ") + std::strerror(errno);
    }
    if (!ok) {
        unlink(temp.c_str());
        throw Error(path, why);
    }
}

Image ReadPng(const std::string& path) {
    FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    png_byte signature[8] = {};
    const bool isPng = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
    if (!isPng) {
        std::fclose(file);
        throw Error(path, "not a PNG file");
    }
    std::rewind(file);
    Image image;
    PngErrorSink sink;
    const bool ok = DecodePng(file, &image, &sink);
    std::fclose(file);
    if (!ok) throw Error(path, std::string("PNG decoding failed: ") + sink.message);
    return image;
}

}  // namespace strata::render

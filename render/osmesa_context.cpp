// OsmesaContext: OSMesaCreateContextExt + OSMesaMakeCurrent on a private RGBA8 buffer.
#include "render/osmesa_context.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <string>

#include "src/common/error.h"

namespace strata::render {

OsmesaContext::OsmesaContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
        throw Error("render", "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                  " is out of range (1..16384)");
    }
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context_ == nullptr) throw Error("render", "OSMesaCreateContextExt failed");
    buffer_.assign(size_t(width) * size_t(height) * 4, 0);
    MakeCurrent();
}

OsmesaContext::~OsmesaContext() {
    if (context_ == nullptr) return;
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
}

void OsmesaContext::MakeCurrent() {
    if (context_ == nullptr ||
        !OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
        if (context_ != nullptr) OSMesaDestroyContext(context_);
        context_ = nullptr;
        throw Error("render", "OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                                  std::to_string(height_) + " buffer");
    }
}

Image OsmesaContext::ReadImage() {
    glFinish();
    Image image(width_, height_);
    const size_t stride = size_t(width_) * 4;
    // OSMesa's buffer is bottom row first (OSMESA_Y_UP); images are top row first.
    for (int y = 0; y < height_; ++y) {
        const uint8_t* from = &buffer_[size_t(height_ - 1 - y) * stride];
        std::copy(from, from + stride, image.Pixel(0, y));
    }
    return image;
}

}  // namespace strata::render

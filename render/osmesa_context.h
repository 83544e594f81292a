// OsmesaContext: an RAII off-screen OpenGL context (RGBA8 colour + 24-bit depth) with no display.
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.h"

struct osmesa_context;  // OSMesaContext from GL/osmesa.h

namespace strata::render {

/// An OSMesa context bound to its own RGBA8 buffer. Current on the calling thread after
/// construction; one context per render, never shared between threads.
class OsmesaContext {
  public:
    /// Creates the context and makes it current. Throws strata::Error if OSMesa refuses.
    OsmesaContext(int width, int height);
    ~OsmesaContext();
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    int Width() const { return width_; }
    int Height() const { return height_; }
    /// Makes this context current on the calling thread.
    void MakeCurrent();
    /// Finishes rendering and returns the buffer as a top-row-first image.
    Image ReadImage();

  private:
    int width_;
    int height_;
    osmesa_context* context_ = nullptr;
    std::vector<uint8_t> buffer_;
};

}  // namespace strata::render

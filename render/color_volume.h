// ColorVolume: a caller's 3-D colour function sampled on a grid, drawn as a 3-D texture.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "render/mesh.h"

namespace strata::render {

/// Maps a point in local metres (x east, y north, z up) to a colour, e.g. the colour of the
/// rock layer at that point. Called from one thread.
using ColorFn = std::function<Color3(double x, double y, double z)>;

/// Texel counts of a ColorVolume. Strata vary fast with z and slowly sideways, hence fine z.
struct ColorVolumeResolution {
    int xy = 64;  ///< texels along the longer horizontal side (the other scales to match)
    int z = 512;  ///< texels from the bottom to the top of the bounds
};

/// RGB8 samples of a ColorFn at texel centres of `bounds` (x fastest, then y, then z).
/// Drawn with per-pixel texture lookups (texture coordinates generated from the object-space
/// position, trilinear filtering), so a layer boundary crossing a steep cliff stays a sharp
/// line one texel (extent/z) thick instead of being smeared across a tall triangle.
struct ColorVolume {
    int nx = 0, ny = 0, nz = 0;
    Bounds bounds;  ///< the box the texels cover (padded to a non-zero thickness)
    std::vector<uint8_t> rgb;
};

/// Samples `color` over `bounds`.
ColorVolume SampleColorVolume(const ColorFn& color, const Bounds& bounds,
                              const ColorVolumeResolution& resolution = {});

/// The default colouring: ElevationRamp over [zMin, zMax].
ColorFn ElevationColor(double zMin, double zMax);

}  // namespace strata::render

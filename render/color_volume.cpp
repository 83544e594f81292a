// ColorVolume: samples a colour callback at the texel centres of a padded bounding box.
#include "render/color_volume.h"

#include <algorithm>
#include <cmath>

#include "render/colormap.h"
#include "src/common/error.h"

namespace strata::render {

ColorVolume SampleColorVolume(const ColorFn& color, const Bounds& bounds,
                              const ColorVolumeResolution& resolution) {
    if (!color) throw Error("render", "no colour function to sample");
    if (bounds.Empty()) throw Error("render", "cannot colour an empty mesh");
    ColorVolume volume;
    volume.bounds = bounds;
    for (int i = 0; i < 3; ++i) {  // keep the texture coordinate transform finite
        const float pad = std::max(1e-3f, 1e-6f * std::fabs(bounds.max[i]));
        if (bounds.max[i] - bounds.min[i] < pad) {
            volume.bounds.min[i] -= pad;
            volume.bounds.max[i] += pad;
        }
    }
    const Vec3 e = volume.bounds.Extent();
    const int xy = std::clamp(resolution.xy, 2, 1024);
    const double longer = std::max(e[0], e[1]);
    volume.nx = std::clamp(int(std::ceil(xy * e[0] / longer)), 2, xy);
    volume.ny = std::clamp(int(std::ceil(xy * e[1] / longer)), 2, xy);
    volume.nz = std::clamp(resolution.z, 2, 2048);
    volume.rgb.resize(size_t(volume.nx) * size_t(volume.ny) * size_t(volume.nz) * 3);
    size_t o = 0;
    for (int k = 0; k < volume.nz; ++k) {
        const double z = volume.bounds.min[2] + (k + 0.5) * e[2] / volume.nz;
        for (int j = 0; j < volume.ny; ++j) {
            const double y = volume.bounds.min[1] + (j + 0.5) * e[1] / volume.ny;
            for (int i = 0; i < volume.nx; ++i) {
                const double x = volume.bounds.min[0] + (i + 0.5) * e[0] / volume.nx;
                const Rgba8 c = ToRgba8(color(x, y, z));
                volume.rgb[o++] = c[0];
                volume.rgb[o++] = c[1];
                volume.rgb[o++] = c[2];
            }
        }
    }
    return volume;
}

ColorFn ElevationColor(double zMin, double zMax) {
    const double range = std::max(zMax - zMin, 1e-9);
    return [zMin, range](double, double, double z) { return ElevationRamp((z - zMin) / range); };
}

}  // namespace strata::render

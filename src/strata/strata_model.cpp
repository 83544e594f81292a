// Layer boundaries, layer lookup, and the ordering checks of the strata model.
#include "src/strata/strata_model.h"

#include <cmath>
#include <sstream>

#include "src/common/error.h"

namespace strata {

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Hash of a lattice point and seed to [0, 1) (deterministic across platforms).
double Hash(int64_t x, int64_t y, uint32_t seed) {
    uint64_t h = uint64_t(x) * 0x9E3779B97F4A7C15ull ^ uint64_t(y) * 0xC2B2AE3D27D4EB4Full ^
                 uint64_t(seed) * 0x165667B19E3779F9ull;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return double(h >> 11) * (1.0 / 9007199254740992.0);
}

/// Smooth value noise in [-1, 1] with unit wavelength.
double ValueNoise(double x, double y, uint32_t seed) {
    const double fx = std::floor(x), fy = std::floor(y);
    const double tx = x - fx, ty = y - fy;
    const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
    const int64_t ix = int64_t(fx), iy = int64_t(fy);
    const double a = Hash(ix, iy, seed), b = Hash(ix + 1, iy, seed);
    const double c = Hash(ix, iy + 1, seed), d = Hash(ix + 1, iy + 1, seed);
    return 2.0 * ((a * (1 - sx) + b * sx) * (1 - sy) + (c * (1 - sx) + d * sx) * sy) - 1.0;
}
}  // namespace

StrataModel::StrataModel(std::vector<LayerSpec> layers, uint32_t seed)
    : layers_(std::move(layers)), rasterTops_(layers_.size()), seed_(seed) {
    if (layers_.size() < 2)
        throw Error("layers", "a strata preset needs at least one layer above the bedrock");
    for (size_t i = 0; i < layers_.size(); ++i) {
        const LayerSpec& l = layers_[i];
        const std::string key =
            l.presetKey.empty() ? "layers[" + std::to_string(i) + "]" : l.presetKey;
        if (l.erodible && !(l.activationEnergy > 0.0))
            throw Error(key + ".activation_energy", "must be positive");
        if (l.topKind == LayerTopKind::FromAbove && i + 1 < layers_.size() && !(l.thickness > 0.0))
            throw Error(key + ".thickness", "must be positive");
        if (!(l.noiseWavelength > 0.0)) throw Error(key + ".noise_wavelength", "must be positive");
        if (std::fabs(l.dipDegrees) >= 89.0) throw Error(key + ".dip", "must be below 89 degrees");
    }
    if (layers_.back().erodible)
        throw Error(
            "layers[" + std::to_string(layers_.size() - 1) + "].erodible",
            "the last layer is the bedrock that closes the bottom: it must be non-erodible");
}

void StrataModel::SetRasterTop(int i, std::function<double(double, double)> top) {
    rasterTops_.at(size_t(i)) = std::move(top);
}

double StrataModel::Noise(int i, double x, double y) const {
    const LayerSpec& l = layers_[size_t(i)];
    if (l.noiseAmplitude == 0.0) return 0.0;
    return l.noiseAmplitude *
           ValueNoise(x / l.noiseWavelength, y / l.noiseWavelength, seed_ + 7919u * uint32_t(i));
}

double StrataModel::TopOf(int i, double x, double y, double surface) const {
    if (i == 0) return surface;
    const LayerSpec& l = layers_[size_t(i)];
    switch (l.topKind) {
        case LayerTopKind::Elevation: {
            const double az = l.dipDirectionDegrees * kPi / 180.0;
            const double along = x * std::sin(az) + y * std::cos(az);
            return l.topElevation - along * std::tan(l.dipDegrees * kPi / 180.0) + Noise(i, x, y);
        }
        case LayerTopKind::Raster:
            if (!rasterTops_[size_t(i)])
                throw Error(l.presetKey + ".top_raster", "raster top was not loaded");
            return rasterTops_[size_t(i)](x, y) + Noise(i, x, y);
        case LayerTopKind::FromAbove:
        default:
            return TopOf(i - 1, x, y, surface) - layers_[size_t(i - 1)].thickness + Noise(i, x, y);
    }
}

int StrataModel::LayerAt(double x, double y, double z, double surface) const {
    for (int i = 1; i < count(); ++i)
        if (z > TopOf(i, x, y, surface)) return i - 1;
    return bedrock();
}

void StrataModel::CheckOrdering(const std::function<double(double, double)>& surfaceAt,
                                double sizeX, double sizeY, double step) const {
    for (double y = 0; y <= sizeY; y += step)
        for (double x = 0; x <= sizeX; x += step) {
            const double s = surfaceAt(x, y);
            for (int i = 2; i < count(); ++i) {
                const double above = TopOf(i - 1, x, y, s), top = TopOf(i, x, y, s);
                if (top > above + 1e-6) {
                    std::ostringstream m;
                    m << "layer '" << layers_[size_t(i)].name << "' has its top at " << top
                      << " m, above the top of '" << layers_[size_t(i - 1)].name << "' (" << above
                      << " m) at local x=" << x << ", y=" << y << ": the layers overlap";
                    const std::string key = layers_[size_t(i)].presetKey.empty()
                                                ? "layers[" + std::to_string(i) + "]"
                                                : layers_[size_t(i)].presetKey;
                    throw Error(key + ".top", m.str());
                }
            }
        }
}

std::vector<std::string> StrataModel::ThinLayers(
    const std::function<double(double, double)>& surfaceAt, double sizeX, double sizeY, double step,
    double spacing) const {
    // A buried layer is thin where its own top-to-bottom thickness is below the spacing (where
    // it exists at all); the top layer only when it is thin everywhere (cliffs cut every layer
    // to nothing at their edges, which is not a thin layer).
    std::vector<std::string> thin;
    for (int i = 0; i + 1 < count(); ++i) {
        double minThickness = 1e30, maxThickness = 0.0;
        for (double y = 0; y <= sizeY; y += step)
            for (double x = 0; x <= sizeX; x += step) {
                const double s = surfaceAt(x, y);
                const double top = TopOf(i, x, y, s), bottom = TopOf(i + 1, x, y, s);
                if (top <= bottom || (i > 0 && s <= bottom)) continue;
                minThickness = std::min(minThickness, top - bottom);
                maxThickness = std::max(maxThickness, top - bottom);
            }
        const double measure = i == 0 ? maxThickness : minThickness;
        if (measure < spacing) thin.push_back(layers_[size_t(i)].name);
    }
    return thin;
}

}  // namespace strata

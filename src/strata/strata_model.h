// The layered-rock model: ordered strata, each with an activation energy and a boundary
// geometry (thickness below the surface, or an absolute, optionally tilted and warped, top).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace strata {

/// How a layer's top surface is defined.
enum class LayerTopKind {
    FromAbove,  ///< the previous layer's top minus its thickness (follows the terrain)
    Elevation,  ///< an absolute elevation (m), optionally tilted and warped by noise
    Raster,     ///< elevation read from a raster with the terrain's grid (path)
};

struct LayerSpec {
    std::string name;
    std::array<float, 3> colour{0.6f, 0.6f, 0.6f};  ///< linear RGB in [0, 1]
    double activationEnergy = 1.0;                  ///< E0 (m^2/s, see cuda/dissolution_params.h)
    bool erodible = true;                           ///< the last layer (bedrock) is not
    LayerTopKind topKind = LayerTopKind::FromAbove;
    double thickness = 1.0;            ///< m; for FromAbove layers (and the top layer)
    double topElevation = 0.0;         ///< m; for Elevation layers, at the terrain's local origin
    double dipDegrees = 0.0;           ///< tilt of an Elevation top
    double dipDirectionDegrees = 0.0;  ///< azimuth the top descends towards (0 = +y, 90 = +x)
    double noiseAmplitude = 0.0;       ///< m, seeded value noise warping the top
    double noiseWavelength = 10.0;     ///< m
    std::string rasterPath;            ///< for Raster tops
    std::string presetKey;             ///< e.g. "layers[2]", for error messages
};

/// Strata ordered top to bottom; the last one closes the bottom and is non-erodible bedrock.
/// Layer i occupies top(i+1) < z <= top(i); the top layer extends up to the terrain surface.
class StrataModel {
  public:
    StrataModel() = default;
    /// Validates the layers (at least two, bedrock last and non-erodible, energies > 0).
    StrataModel(std::vector<LayerSpec> layers, uint32_t seed);

    const std::vector<LayerSpec>& layers() const { return layers_; }
    int count() const { return int(layers_.size()); }
    int bedrock() const { return count() - 1; }

    /// Top of layer i at (x, y) (local metres) under a terrain surface height `surface`.
    double TopOf(int i, double x, double y, double surface) const;
    /// The layer holding the point (x, y, z) under the terrain surface `surface`.
    int LayerAt(double x, double y, double z, double surface) const;

    /// Throws strata::Error naming the preset key when a layer top lies above the one before it
    /// (overlapping layers) anywhere on the sampled grid; `surfaceAt` gives the terrain height.
    void CheckOrdering(const std::function<double(double, double)>& surfaceAt, double sizeX,
                       double sizeY, double step) const;
    /// Names of layers thinner than `spacing` somewhere on the grid (to report).
    std::vector<std::string> ThinLayers(const std::function<double(double, double)>& surfaceAt,
                                        double sizeX, double sizeY, double step,
                                        double spacing) const;

    /// Raster tops are resolved by the caller (GDAL lives outside this library).
    void SetRasterTop(int i, std::function<double(double, double)> top);

  private:
    double Noise(int i, double x, double y) const;
    std::vector<LayerSpec> layers_;
    std::vector<std::function<double(double, double)>> rasterTops_;
    uint32_t seed_ = 1;
};

}  // namespace strata

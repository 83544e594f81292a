// ErodedSurface: the final particles turned back into rock: new surface heights, erosion
// depth, exposed layer, dissolved rock per layer, and the full solid for topology and OpenVDB.
#pragma once

#include <string>
#include <vector>

#include "cuda/particles.h"
#include "src/export/occupancy_grid.h"
#include "src/scene/scene_builder.h"
#include "src/strata/strata_model.h"
#include "src/terrain/heightfield.h"

namespace strata {

struct LayerTally {
    std::string name;
    double sampledVolume = 0.0;    ///< m^3 of erodible rock that was simulated
    double dissolvedVolume = 0.0;  ///< m^3 that left the solid
};

/// Per-column results on the rock lattice (nx * ny, x fastest, y up).
struct ErodedSurface {
    int nx = 0, ny = 0;
    double spacing = 0.0;
    std::vector<float> surfaceLowering;     ///< m the top surface went down (0 where untouched)
    std::vector<float> dissolvedThickness;  ///< m of rock dissolved in the column (undercuts too)
    std::vector<float> exposedLayer;        ///< layer id at the new surface (NaN: no terrain)
    std::vector<std::vector<float>> dissolvedPerLayer;  ///< per layer: m dissolved per column
    std::vector<LayerTally> layers;
    OccupancyGrid solid;  ///< the eroded solid, from the lowest sampled rock to the terrain top
    size_t dissolvedParticles = 0;
};

/// Reads which rock voxels dissolved from the final particles (by creation id).
ErodedSurface ComputeErodedSurface(const BuiltScene& scene, const HostParticles& final);

/// The eroded heightmap on the input's own grid: original height minus the surface lowering,
/// interpolated from the rock lattice; cells with no lowering keep their original bits.
Heightfield ErodedHeightfield(const Heightfield& input, const ErodedSurface& e);

/// A per-column lattice quantity carried to the input's grid (nearest column), NaN-free:
/// cells off the lattice or invalid get `fill`.
std::vector<float> ToInputGrid(const Heightfield& input, const ErodedSurface& e,
                               const std::vector<float>& values, float fill);

}  // namespace strata

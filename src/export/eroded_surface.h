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
    /// m the top surface went down (0 where untouched; negative where a loose piece of rock
    /// came to rest above it)
    std::vector<float> surfaceLowering;
    std::vector<float> dissolvedThickness;  ///< m of rock dissolved in the column (undercuts too)
    std::vector<float> exposedLayer;        ///< layer id at the new surface (NaN: no terrain)
    std::vector<float>
        latticeSurface;  ///< m, the terrain height the column was built at (NaN: closed)
    std::vector<std::vector<float>> dissolvedPerLayer;  ///< per layer: m dissolved per column
    std::vector<LayerTally> layers;
    OccupancyGrid solid;  ///< the eroded solid, from the lowest sampled rock to the terrain top
    size_t dissolvedParticles = 0;
    /// Rock particles of loose pieces away from where they were sampled: their voxels there
    /// are empty, and they fill the voxels they lie in now.
    size_t movedParticles = 0;
    size_t movedOutside = 0;  ///< of them, lying outside the lattice (left out of the solid)
};

/// Reads which rock voxels dissolved from the final particles (by creation id), and where rock
/// that moved (a loose piece, more than a quarter spacing from its lattice point) lies now.
ErodedSurface ComputeErodedSurface(const BuiltScene& scene, const HostParticles& final);

/// The eroded heightmap on the input's own grid. An input cell can lie metres above or below
/// the centre of the lattice column it falls in (at a cliff), so a cell more than half a spacing
/// from its column's height follows the one of its four nearest columns whose height is nearest
/// its own (ToInputGrid and the masks likewise), and: under a loose piece at rest
/// a cell takes the piece's top plus at most half a spacing of its own offset from the column
/// (carrying the whole offset put cells beside the fallen arch of arch-collapse 1.3 m above the
/// terrain's top); where rock dissolved a cell goes down with its column but not more than half
/// a spacing below the column's new top (it went below the non-erodible bedrock) and never up.
/// Cells with no change keep their original bits.
Heightfield ErodedHeightfield(const Heightfield& input, const ErodedSurface& e);

/// How far each cell of the input's grid went down from `input` to `eroded` (m; negative under a
/// piece at rest, 0 where unchanged): the erosion_depth mask.
std::vector<float> ErosionDepth(const Heightfield& input, const Heightfield& eroded);

/// A per-column lattice quantity carried to the input's grid (each cell's column as the
/// heightmap takes it: its own, or at a cliff the nearest at its height), NaN-free: cells off
/// the lattice or invalid get `fill`.
std::vector<float> ToInputGrid(const Heightfield& input, const ErodedSurface& e,
                               const std::vector<float>& values, float fill);

}  // namespace strata

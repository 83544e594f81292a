// SceneBuilder: heightfield + strata + water -> particles, only as deep and as wide as the
// water can reach, plus the voxel layout that turns the final particles back into a solid.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cuda/simulation.h"
#include "src/scene/scene_config.h"
#include "src/strata/strata_model.h"
#include "src/terrain/heightfield.h"

namespace strata {

/// The rock lattice: voxel (i, j, k) has its centre at (i + 1/2, j + 1/2) * spacing,
/// zLow + (k + 1/2) * spacing. Solute particles sit at voxel centres, so a dissolved particle
/// is exactly one voxel of rock gone.
struct RockLattice {
    int nx = 0, ny = 0, nz = 0;  ///< nz spans zLow .. the highest terrain point
    double spacing = 0.0;
    double zLow = 0.0;
    int simTopK = 0;             ///< voxels k < simTopK lie below water level + splash height
    std::vector<float> surface;  ///< terrain height per column (closure height where `closed`)
    /// 1 where the terrain is invalid (nodata): the column is closed with non-erodible rock up
    /// to the mean height of its nearest valid neighbours, so water cannot pour into a hole the
    /// real terrain does not have; nothing there dissolves and the output keeps the nodata.
    std::vector<uint8_t> closed;
    std::vector<int> voxelOfParticle;  ///< per particle id: voxel index, -1 for fluid/walls
    std::vector<uint8_t> wet;          ///< per column: 1 under still water (water.fill)
    std::vector<uint8_t> reachable;    ///< per column: 1 where water can reach (rock is kept)

    size_t Column(int i, int j) const { return size_t(j) * size_t(nx) + size_t(i); }
    size_t Voxel(int i, int j, int k) const { return (size_t(k) * ny + j) * nx + i; }
    double X(int i) const { return (i + 0.5) * spacing; }
    double Y(int j) const { return (j + 0.5) * spacing; }
    double Z(int k) const { return zLow + (k + 0.5) * spacing; }
    bool Rock(int i, int j, int k) const {
        const float s = surface[Column(i, j)];
        return Z(k) < s;
    }
};

/// Counts before anything is allocated.
struct SceneEstimate {
    size_t fluid = 0, solute = 0, shell = 0, boundary = 0;
    size_t reserve = 0;  ///< water.fill = river: inactive water its inflows emit during the run
    size_t bytes = 0;    ///< particle core memory
    size_t Total() const { return fluid + solute + shell + boundary + reserve; }
};

struct BuiltScene {
    HostParticles particles;
    SimulationConfig sim;
    RockLattice lattice;
    StrataModel strata;
    SceneEstimate counts;
    std::vector<std::string> thinLayers;  ///< layers thinner than the rock spacing
};

/// Loads the heights of a layer whose top is a raster (`top_raster`), as a function of local
/// (x, y). Supplied by callers that can read rasters (GDAL lives outside this library).
using RasterTopLoader = std::function<std::function<double(double, double)>(const LayerSpec&)>;

/// The strata of `config`, raster tops read through `rasterTops`. With `approximate` and no
/// loader, raster tops stand in as the layer above's thickness (an estimate needs no raster).
StrataModel MakeStrata(const SceneConfig& config, const RasterTopLoader& rasterTops,
                       bool approximate);

/// Samples the scene. Throws strata::Error before allocating particles when the scene cannot
/// fit in `memoryLimit` bytes (0 = the backend's free memory) or exceeds the core's limits.
BuiltScene BuildScene(const SceneConfig& config, const Heightfield& terrain, Backend backend,
                      size_t memoryLimit = 0, const RasterTopLoader& rasterTops = {});

/// Particle counts and memory the scene would need (no particles are made).
SceneEstimate EstimateScene(const SceneConfig& config, const Heightfield& terrain);

/// How far below the terrain surface water can ever interact with anything: the erodible band
/// (`erodeVoxels` rock voxels of `soluteSpacing`), the water's clearance and a kernel radius
/// (2 `spacing`), with half a spacing to spare. Walls deeper than this are never reached.
inline double WaterReachBelowSurface(int erodeVoxels, double soluteSpacing, double spacing) {
    return erodeVoxels * soluteSpacing + 2.5 * spacing;
}

/// Bilinear terrain height at local (x, y); NaN where any corner is invalid or outside.
double SampleHeight(const Heightfield& hf, double x, double y);

}  // namespace strata

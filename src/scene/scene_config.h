// SceneConfig: everything a run needs (terrain source, strata, water, forces, resolution).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cuda/dissolution_params.h"
#include "cuda/sph_params.h"
#include "src/strata/strata_model.h"

namespace strata {

/// A built-in terrain, so presets run with no input file.
struct TerrainGenerator {
    /// "" (input file) | headland | sea-stacks | stack-arch | mesa | canyon | river-bed
    std::string kind;
    double sizeX = 24.0;     ///< m
    double sizeY = 16.0;     ///< m
    double cellSize = 0.25;  ///< m
    double base = 1.0;       ///< seabed / valley floor height (m)
    double height = 8.0;     ///< land / feature top height (m)
    double width = 4.0;      ///< feature width (m): headland tip, mesa, canyon
    double neck = 2.4;       ///< narrowest width of a headland (m)
};

/// One stretch of a river resolved on the input (ResolveRiver): its D8 path in local metres
/// (x east, y north as SampleHeight has them) with the bed height of the depression-filled
/// surface, downstream order, and its channel.
struct RiverPath {
    std::vector<std::array<double, 3>> points;  ///< x, y, bed z (m); at least 2
    double discharge = 0.0;                     ///< m^3/s through this stretch
    double width = 0.0, depth = 0.0;            ///< the channel's (m)
    bool hasInflow = false;  ///< starts at a source: an inflow emits the discharge there
};

/// water.fill = "river": sources, discharge and the channel's cross-section.
struct RiverSettings {
    /// main (the main river) | area (every channel head) | mask (cells > 0 of `mask`)
    std::string source = "main";
    std::string mask;  ///< raster of the input's size: its cells > 0 are sources (source = mask)
    /// The cells of `mask` > 0 (row-major input indices), read by ErodeIo::ReadRiverMask
    std::vector<uint32_t> maskSources;
    double minArea = 10.0;         ///< km^2: contributing area where a channel begins
    double discharge = 0.0;        ///< m^3/s entering at each source (required, > 0)
    double width = 0.0;            ///< m; 0 = hydraulic geometry, RiverChannelWidth
    double depth = 0.0;            ///< m; 0 = hydraulic geometry, RiverChannelDepth
    double bankWidth = 0.0;        ///< m of bank each side of the channel; 0 = the width
    std::vector<RiverPath> paths;  ///< set by ResolveRiver; without them "river" is refused
};

struct WaterSettings {
    double level = 4.0;         ///< m, local heights
    double splashHeight = 2.0;  ///< rock above level + splash is never reached: not simulated
    /// Where the terrain holds water below `level`: "sea" (connected to the terrain's edge, so
    /// closed pits stay dry), "all" (every column below the level) or "lake" (connected to the
    /// seed cell lake_col, lake_row; `level` becomes lake_level, see ResolveLake).
    std::string fill = "sea";
    double lakeCol = -1.0, lakeRow = -1.0;  ///< the lake's seed: a cell of the input raster
    double lakeLevel = 0.0;                 ///< m; 0 = "auto": the seed basin's spill height
    /// The seed in local metres (x east, y north of the terrain's first column and last row),
    /// set by ResolveLake; without it a "lake" fill is refused.
    std::optional<std::array<double, 2>> lakeXY;
    RiverSettings river;  ///< water.fill = "river"
};

struct ForceSettings {
    double waveAmplitude = 0.0;        ///< m/s^2 (0 = no waves)
    double wavePeriod = 4.0;           ///< s
    double waveDirection = 90.0;       ///< degrees clockwise from +y (90 = along +x)
    double currentAcceleration = 0.0;  ///< m/s^2 (0 = no current)
    double currentSpeed = 1.0;         ///< m/s the current settles at
    double currentDirection = 90.0;    ///< degrees clockwise from +y
    bool periodic = false;             ///< periodic x/y along the current (a river channel)
};

struct SimSettings {
    double spacing = 0.3;               ///< fluid particle spacing (m); 0 = "auto"
    uint32_t maxParticles = 0;          ///< budget of the auto spacing (0 = backend default)
    double soluteSpacing = 0.0;         ///< rock lattice spacing (m); 0 = spacing
    double duration = 30.0;             ///< simulated seconds
    double erosionDepth = 1.5;          ///< rock sampled this deep below any reachable surface (m)
    double maxSpeed = 3.0;              ///< expected largest flow speed (m/s): sets the sound speed
    double viscosity = 0.1;             ///< water's kinematic viscosity nu (m^2/s)
    double artificialViscosity = 0.01;  ///< Monaghan alpha (stability only)
    double cfl = 0.4;                   ///< CFL number of the adaptive time step
    PressureSolver solver = PressureSolver::Wcsph;  ///< sim.solver: wcsph | dfsph
    double dtMax = 5e-3;                            ///< largest time step (s)
    double frameInterval = 0.0;                     ///< s between time-lapse frames (0 = none)
    double checkpointInterval = 300.0;  ///< wall s between checkpoints (--checkpoint DIR)
    bool dissolution = true;
    double epsilon = 1e-5;                                          ///< thermal term of Eq. 3 (m/s)
    DissolutionModel dissolutionModel = DissolutionModel::Surface;  ///< surface | paper
    double dissolutionRate = 0.3;                                   ///< surface model's Z (m/s)
    double faceFilterRadius = 0.0;  ///< surface model: radius of the face-velocity filter (m)
    bool rigidBodies = true;      ///< rock cut loose moves as rigid bodies (src/erode/loose_rock.h)
    double rockDensity = 2500.0;  ///< density of the rock's loose pieces (kg/m^3)
    bool bodiesSleep = true;      ///< a loose piece at rest sleeps (RigidWorld::SetSleep)
};

/// Rock cut loose can move as rigid bodies in a run with these settings (src/erode/erode_run.cpp
/// makes its LooseRock then): the bodies' arrays belong in the memory plan.
inline bool BodiesMayMove(const SimSettings& s) {
    return s.rigidBodies && s.dissolution && s.duration > 0.0 && s.solver != PressureSolver::Dfsph;
}

struct InputSettings {
    int band = 1;
    double verticalMin = 0.0, verticalMax = 0.0;  ///< for PNG / integer rasters (both 0 = unset)
    double heightOffset = 0.0;        ///< added to input heights so water.level applies (m)
    int rawWidth = 0, rawHeight = 0;  ///< cells of a headerless .r16 / .r32 input (0 = unset)
    double cellSize = 1.0;            ///< metres per cell of a .r16 / .r32 input
    /// auto | relief | none: how a preset meets an input heightfield (see preset_fit.h)
    std::string fit = "auto";
};

struct SceneConfig {
    std::string name;
    std::string description;
    TerrainGenerator terrain;
    WaterSettings water;
    ForceSettings forces;
    SimSettings sim;
    InputSettings input;
    std::vector<LayerSpec> layers;
    uint32_t seed = 1;

    double SoluteSpacing() const { return sim.soluteSpacing > 0 ? sim.soluteSpacing : sim.spacing; }
};

}  // namespace strata

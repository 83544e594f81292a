// water.fill = "river": which columns of a grid the channel and its banks cover, how high the
// river's water stands there, and the inflows that emit its discharge.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cuda/platform.h"
#include "src/scene/scene_config.h"

namespace strata {

/// Hydraulic geometry (Leopold & Maddock 1953, downstream exponents b = 0.5, f = 0.4):
/// channel width 4 Q^0.5 m and depth 0.3 Q^0.4 m for a discharge Q in m^3/s (mean velocity
/// Q / (w d) = 0.83 Q^0.1 m/s). The coefficients are typical of alluvial rivers; set
/// water.river_width and river_depth to choose a channel instead.
double RiverChannelWidth(double discharge);
double RiverChannelDepth(double discharge);

/// The mean velocity of a channel carrying its discharge through its cross-section, Q / (w d)
/// (m/s): what its water moves at when a run starts (a river already running, not a standing
/// lake released at once) and about what its inflow emits at.
double RiverMeanSpeed(const RiverPath& path);

/// Column centres of a grid: (x0 + i dx, y0 + j dy) in local metres (dy < 0 for row order).
struct ColumnGrid {
    int nx = 0, ny = 0;
    double x0 = 0.0, y0 = 0.0, dx = 1.0, dy = 1.0;
    size_t Index(int i, int j) const { return size_t(j) * size_t(nx) + size_t(i); }
};

/// The banks of a river's channel on a grid, per column of its corridor: how far it lies
/// outside the channel and how high the water beside it stands. A river must be 3 particles
/// deep, and at the spacings a CPU affords that stands higher than most valleys' sides (on the
/// Jacksboro tile, water 150 m over the D8 bed covers the terrain 300 m either side of the
/// path at every point): where a bank lies lower than the water's surface, the water spilled
/// over it, eroded the bank tops and drained off the corridor. Levees raise those banks: walls
/// along the channel's edge (LeveeShare) up to LeveeTop.
struct RiverBanks {
    /// Corridor columns: the distance to the nearest path less that channel's half width (m,
    /// <= 0 in the channel); 1e30 outside the corridor.
    std::vector<float> outside;
    /// Corridor columns: the water's surface at the path point nearest (bed + depth); -1e30
    /// outside the corridor.
    std::vector<float> water;
    /// The top of the levee a corridor column would hold (where LeveeShare puts one), with
    /// terrain height `terrain`: `freeboard` above the water beside it (the splash height: the
    /// simulated slab ends there) where the bank lies below that; -1e30 where none is needed.
    double LeveeTop(size_t e, double terrain, double freeboard) const {
        if (e >= outside.size() || !(outside[e] < 1e30f)) return -1e30;
        const double top = double(water[e]) + freeboard;
        return terrain < top ? top : -1e30;
    }
    /// The share of column e inside the levee: the band `thickness` wide along the channel's
    /// edge. A lattice column (`width` 0) is in or out by its centre; a planner's entry `width`
    /// metres across gets the part of [outside - width / 2, outside + width / 2] in the band.
    double LeveeShare(size_t e, double thickness, double width) const {
        if (e >= outside.size()) return 0.0;
        const double o = outside[e];
        if (!(width > 0)) return o > 0.0 && o <= thickness ? 1.0 : 0.0;
        const double in = std::min(o + 0.5 * width, thickness) - std::max(o - 0.5 * width, 0.0);
        return std::clamp(in / width, 0.0, 1.0);
    }
};

/// A levee's thickness at fluid spacing `spacing`: two spacings, as thick as the box walls
/// (a kernel radius of wall keeps the water's neighbour sums whole).
inline double RiverLeveeThickness(double spacing) { return 2.0 * spacing; }

/// The channel and its banks on a grid: a column belongs to the channel when its centre lies
/// within half the channel's width of a river path (the segments between its D8 cell centres),
/// to the banks within a further bank width (water.river_bank_width, "auto" = the width).
struct RiverCorridor {
    std::vector<uint8_t> channel;   ///< 1 on channel columns
    std::vector<uint8_t> corridor;  ///< 1 on channel and bank columns: only they are simulated
    /// Channel columns: the water's surface, the bed of the nearest path point (linear along
    /// its segment) + the channel's depth; -1e30 elsewhere.
    std::vector<float> waterTop;
    /// Channel columns: the water's starting velocity (m/s, x and y), RiverMeanSpeed along the
    /// nearest path's smoothed downstream direction; 0 elsewhere.
    std::vector<std::array<float, 2>> flow;
    RiverBanks banks;             ///< every corridor column's distance and water beside it
    double highestWater = -1e30;  ///< the highest waterTop (m)
    double lowestBed = 1e30;      ///< the lowest bed of the paths (m)
};

/// O(path length x corridor width^2 / column area). Throws UsageError naming water.fill when
/// `river.paths` is empty (ResolveRiver did not run).
RiverCorridor RiverCorridorColumns(const RiverSettings& river, const ColumnGrid& grid);

/// One inflow: a cross-section of the channel at a source, `across` x `up` lattice slots of the
/// fluid spacing, emitting one layer of slots every `period` seconds at `speed` along `dir`:
/// across * up * spacing^3 / period = the discharge, every particle counted by integer.
struct RiverInflow {
    double x = 0.0, y = 0.0, bed = 0.0;  ///< the source (local m) and its bed height
    Vec3 dir{1, 0, 0};                   ///< horizontal unit vector downstream
    int across = 1, up = 1;
    double period = 0.0;  ///< s between layers
    double speed = 0.0;   ///< m/s: one spacing per period
    size_t layers = 0;    ///< layers emitted within `duration`
    size_t Particles() const { return size_t(across) * size_t(up) * layers; }
};

/// The inflows at the sources of `river.paths` for fluid spacing `spacing` and a run of
/// `duration` simulated seconds (layer L leaves at (L + 1) period, L < layers).
std::vector<RiverInflow> RiverInflows(const RiverSettings& river, double spacing, double duration);

/// Reserve particles all inflows need: the sum of RiverInflow::Particles.
size_t RiverReserveParticles(const std::vector<RiverInflow>& inflows);

}  // namespace strata

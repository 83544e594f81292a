// Which columns of a height grid lie under still water: water.fill's rule on the scene's grid.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "src/scene/river_corridor.h"
#include "src/scene/scene_config.h"

namespace strata {

/// A grid column (i, j), row-major index j * nx + i.
struct GridColumn {
    int i = 0, j = 0;
};

/// 1 for the columns of the nx x ny grid `heights` (row-major, no holes) under still water at
/// `water.level`: connected through columns below it to the grid's edge ("sea"), all below it
/// ("all"), or connected to `lakeSeed` ("lake": the grid column of water.lakeXY;
/// the lowest of it and its 8 neighbours seeds the flood, so a seed in a narrow lake still
/// lands in water on a coarse grid). Throws UsageError naming water.fill for another value or
/// for "lake" without a seed.
std::vector<uint8_t> StillWaterColumns(const std::vector<float>& heights, int nx, int ny,
                                       const WaterSettings& water,
                                       std::optional<GridColumn> lakeSeed);

/// 1 for the columns water can reach: the `wet` ones and those 8-connected to them through
/// columns whose terrain lies below `ceiling` (water.level + water.splash_height, the top of
/// the simulated slab: water never rises above it). Rock is sampled only under and beside
/// these, so a dry valley that no water can enter costs no particles. O(N).
std::vector<uint8_t> WaterReachableColumns(const std::vector<float>& heights, int nx, int ny,
                                           const std::vector<uint8_t>& wet, double ceiling);

/// Where a scene's water is on a grid of columns, as the builder and the planner both lay it.
struct WaterColumns {
    std::vector<uint8_t> wet;        ///< columns holding water
    std::vector<uint8_t> reachable;  ///< columns water can reach: rock is sampled beside them
    std::vector<float> top;          ///< per column: the water's surface (m)
    double highest = 0.0;            ///< the highest water surface (m)
    RiverBanks banks;                ///< a river's banks, for its levees (else empty)
    std::vector<std::array<float, 2>> flow;  ///< a river's starting velocity (else empty)
};

/// water.fill = river: the channel up to its surface, the corridor and its banks
/// (RiverCorridorColumns);
/// otherwise still water to water.level (StillWaterColumns) and the columns it reaches below
/// level + splash height (WaterReachableColumns). `grid` places the columns in metres (the
/// river's paths are), `lakeSeed` is the grid column of water.lakeXY.
WaterColumns SceneWaterColumns(const SceneConfig& config, const std::vector<float>& heights,
                               const ColumnGrid& grid, std::optional<GridColumn> lakeSeed);

}  // namespace strata

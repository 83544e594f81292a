// Which columns of a height grid lie under still water: water.fill's rule on the scene's grid.
#pragma once

#include <cstdint>
#include <vector>

#include "src/scene/scene_config.h"

namespace strata {

/// 1 for the columns of the nx x ny grid `heights` (row-major, no holes) under still water at
/// `water.level`: connected through columns below it to the grid's edge ("sea"), or all below
/// it ("all"). Throws UsageError naming water.fill for another value.
std::vector<uint8_t> StillWaterColumns(const std::vector<float>& heights, int nx, int ny,
                                       const WaterSettings& water);

}  // namespace strata

// water.fill = "lake": a lake seeded at a cell of the input raster, full to its basin's brim
// unless water.lake_level says otherwise.
#pragma once

#include <string>

#include "src/scene/scene_config.h"
#include "src/terrain/heightfield.h"

namespace strata {

/// For water.fill = "lake": checks the seed (water.lake_col, lake_row: a valid cell of
/// `terrain`), sets water.lakeX, lakeY (its local metres) and water.level to water.lake_level
/// or, for "auto", to the spill height of the seed's basin (Priority-Flood on the input
/// raster). Returns what it chose, for the run's messages; "" for the other fills. Throws
/// UsageError naming the key at fault, or Error for a seed on nodata or outside any basin.
std::string ResolveLake(SceneConfig& config, const Heightfield& terrain);

/// The largest closed basins of `terrain` as lake seeds (`strata info`): up to `count` lines
/// "col C row R: spill height H m, depth D m, A m^2, V m^3"; empty when there are none.
std::string DescribeLakeSeeds(const Heightfield& terrain, double heightOffset, int count);

}  // namespace strata

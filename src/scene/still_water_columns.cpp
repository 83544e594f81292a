#include "src/scene/still_water_columns.h"

#include "src/common/error.h"
#include "src/hydro/still_water.h"

namespace strata {

std::vector<uint8_t> StillWaterColumns(const std::vector<float>& heights, int nx, int ny,
                                       const WaterSettings& water) {
    if (water.fill == "all") {
        std::vector<uint8_t> wet(heights.size());
        for (size_t c = 0; c < heights.size(); ++c) wet[c] = heights[c] < water.level;
        return wet;
    }
    if (water.fill != "sea")
        throw UsageError("water.fill", "expected sea or all, got '" + water.fill + "'");
    Heightfield grid;
    grid.width = nx;
    grid.height = ny;
    grid.z = heights;
    grid.valid.assign(heights.size(), 1);
    return hydro::SeaMask(grid, water.level);
}

}  // namespace strata

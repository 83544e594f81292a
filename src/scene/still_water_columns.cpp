#include "src/scene/still_water_columns.h"

#include <algorithm>

#include "src/common/error.h"
#include "src/hydro/still_water.h"

namespace strata {

std::vector<uint8_t> StillWaterColumns(const std::vector<float>& heights, int nx, int ny,
                                       const WaterSettings& water,
                                       std::optional<GridColumn> lakeSeed) {
    if (water.fill == "all") {
        std::vector<uint8_t> wet(heights.size());
        for (size_t c = 0; c < heights.size(); ++c) wet[c] = heights[c] < water.level;
        return wet;
    }
    if (water.fill != "sea" && water.fill != "lake")
        throw UsageError("water.fill", "expected sea, all or lake, got '" + water.fill + "'");
    Heightfield grid;
    grid.width = nx;
    grid.height = ny;
    grid.z = heights;
    grid.valid.assign(heights.size(), 1);
    if (water.fill == "sea") return hydro::SeaMask(grid, water.level);
    if (!lakeSeed) throw UsageError("water.fill", "lake needs a seed (water.lake_col, lake_row)");
    hydro::LakeSeed seed{std::clamp(lakeSeed->i, 0, nx - 1), std::clamp(lakeSeed->j, 0, ny - 1),
                         water.level};
    const int ci = seed.col, cj = seed.row;
    for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
            const int i = ci + di, j = cj + dj;
            if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
            if (heights[size_t(j) * nx + i] < heights[size_t(seed.row) * nx + seed.col])
                seed.col = i, seed.row = j;
        }
    hydro::StillWaterSources sources;
    sources.lakes.push_back(seed);
    return hydro::StillWaterMask(grid, sources);
}

std::vector<uint8_t> WaterReachableColumns(const std::vector<float>& heights, int nx, int ny,
                                           const std::vector<uint8_t>& wet, double ceiling) {
    std::vector<uint8_t> reach = wet;
    std::vector<size_t> stack;
    for (size_t c = 0; c < wet.size(); ++c)
        if (wet[c]) stack.push_back(c);
    while (!stack.empty()) {
        const size_t c = stack.back();
        stack.pop_back();
        const int i = int(c % size_t(nx)), j = int(c / size_t(nx));
        for (int b = std::max(j - 1, 0); b <= std::min(j + 1, ny - 1); ++b)
            for (int a = std::max(i - 1, 0); a <= std::min(i + 1, nx - 1); ++a) {
                const size_t n = size_t(b) * size_t(nx) + size_t(a);
                if (reach[n] || !(heights[n] < ceiling)) continue;
                reach[n] = 1;
                stack.push_back(n);
            }
    }
    return reach;
}

WaterColumns SceneWaterColumns(const SceneConfig& config, const std::vector<float>& heights,
                               const ColumnGrid& grid, std::optional<GridColumn> lakeSeed) {
    WaterColumns w;
    if (config.water.fill == "river") {
        RiverCorridor r = RiverCorridorColumns(config.water.river, grid);
        w.wet.assign(heights.size(), 0);
        for (size_t e = 0; e < heights.size(); ++e)
            w.wet[e] = r.channel[e] && heights[e] < r.waterTop[e];
        w.reachable = std::move(r.corridor);
        w.top = std::move(r.waterTop);
        w.highest = r.highestWater;
        w.banks = std::move(r.banks);
        w.flow = std::move(r.flow);
        return w;
    }
    w.wet = StillWaterColumns(heights, grid.nx, grid.ny, config.water, lakeSeed);
    w.reachable = WaterReachableColumns(heights, grid.nx, grid.ny, w.wet,
                                        config.water.level + config.water.splashHeight);
    w.top.assign(heights.size(), float(config.water.level));
    w.highest = config.water.level;
    return w;
}

}  // namespace strata

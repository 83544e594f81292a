#include "src/scene/terrain_profile.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "src/common/error.h"
#include "src/scene/height_closure.h"

namespace strata {

namespace {

/// |dz/dx| + |dz/dy| at a cell by central differences over its valid neighbours (one-sided at
/// edges and next to holes; 0 where neither neighbour is valid).
double SlopeSum(const Heightfield& hf, int c, int r) {
    auto derivative = [&](int dc, int dr, double step) {
        const bool before = c - dc >= 0 && r - dr >= 0 && hf.IsValid(c - dc, r - dr);
        const bool after = c + dc < hf.width && r + dr < hf.height && hf.IsValid(c + dc, r + dr);
        if (before && after) return (hf.At(c + dc, r + dr) - hf.At(c - dc, r - dr)) / (2.0 * step);
        if (after) return (hf.At(c + dc, r + dr) - hf.At(c, r)) / step;
        if (before) return (hf.At(c, r) - hf.At(c - dc, r - dr)) / step;
        return 0.0;
    };
    return std::fabs(derivative(1, 0, hf.cellSizeX)) + std::fabs(derivative(0, 1, hf.cellSizeY));
}

}  // namespace

TerrainProfile ProfileTerrain(const Heightfield& hf, double heightOffset) {
    if (hf.width < 2 || hf.height < 2)
        throw Error(hf.sourcePath, "the heightfield needs at least 2 x 2 cells");
    TerrainProfile t;
    t.block = 1;
    while (size_t((hf.width + t.block - 1) / t.block) *
               size_t((hf.height + t.block - 1) / t.block) >
           TerrainProfile::kMaxProfileEntries)
        ++t.block;
    const int b = t.block;
    t.nx = (hf.width + b - 1) / b;
    t.ny = (hf.height + b - 1) / b;
    t.cellSize = std::min(hf.cellSizeX, hf.cellSizeY);
    t.sizeX = (hf.width - 1) * hf.cellSizeX;
    t.sizeY = (hf.height - 1) * hf.cellSizeY;
    t.stepX = b * hf.cellSizeX;
    t.stepY = b * hf.cellSizeY;
    t.originX = 0.5 * (b - 1) * hf.cellSizeX;
    t.originY = (hf.height - 1) * hf.cellSizeY - 0.5 * (b - 1) * hf.cellSizeY;
    const size_t n = size_t(t.nx) * size_t(t.ny);
    std::vector<double> sum(n, 0.0), slope(n, 0.0);
    std::vector<uint32_t> valid(n, 0), total(n, 0);
    t.lo = 1e300;
    t.hi = -1e300;
    const double invX2 = 0.5 / hf.cellSizeX, invY2 = 0.5 / hf.cellSizeY;
    for (int r = 0; r < hf.height; ++r) {
        const float* z = &hf.z[hf.Index(0, r)];
        const uint8_t* ok = &hf.valid[hf.Index(0, r)];
        const bool inner = r > 0 && r + 1 < hf.height;
        const float* above = inner ? z - hf.width : nullptr;
        const float* below = inner ? z + hf.width : nullptr;
        const uint8_t* okAbove = inner ? ok - hf.width : nullptr;
        const uint8_t* okBelow = inner ? ok + hf.width : nullptr;
        size_t e = t.Index(0, r / b);
        for (int c = 0, inBlock = 0; c < hf.width; ++c) {
            ++total[e];
            if (ok[c]) {
                const double height = z[c] + heightOffset;
                sum[e] += height;
                // Central differences where all four neighbours are valid, else SlopeSum's
                // one-sided ones.
                if (inner && c > 0 && c + 1 < hf.width && ok[c - 1] && ok[c + 1] && okAbove[c] &&
                    okBelow[c])
                    slope[e] += std::fabs(z[c + 1] - z[c - 1]) * invX2 +
                                std::fabs(below[c] - above[c]) * invY2;
                else
                    slope[e] += SlopeSum(hf, c, r);
                ++valid[e];
                t.lo = std::min(t.lo, height);
                t.hi = std::max(t.hi, height);
                ++t.validCells;
            }
            if (++inBlock == b) inBlock = 0, ++e;
        }
    }
    if (t.validCells == 0) throw Error(hf.sourcePath, "the terrain has no valid heights");
    t.height.resize(n);
    t.slope.resize(n);
    t.area.resize(n);
    const double cellArea = hf.cellSizeX * hf.cellSizeY;
    for (size_t e = 0; e < n; ++e) {
        t.height[e] = valid[e] ? float(sum[e] / valid[e]) : NAN;
        t.slope[e] = valid[e] ? float(slope[e] / valid[e]) : 0.0f;
        t.area[e] = float(total[e] * cellArea);
    }
    // The scene builder closes nodata columns with their neighbours' heights: so does the plan.
    t.closed = CloseInvalidHeights(t.height, t.nx, t.ny);
    return t;
}

double TerrainProfile::WetArea(double level) const {
    double a = 0.0;
    for (size_t e = 0; e < height.size(); ++e)
        if (height[e] < level) a += area[e];
    return a;
}

double TerrainProfile::HeightQuantile(double fraction) const {
    std::vector<std::pair<float, float>> byHeight(height.size());
    double total = 0.0;
    for (size_t e = 0; e < height.size(); ++e) {
        byHeight[e] = {height[e], area[e]};
        total += area[e];
    }
    std::sort(byHeight.begin(), byHeight.end());
    double below = 0.0;
    for (const auto& [z, a] : byHeight) {
        below += a;
        if (below >= fraction * total) return z;
    }
    return hi;
}

}  // namespace strata

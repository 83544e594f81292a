#include "src/scene/river_corridor.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "src/common/error.h"

namespace strata {

double RiverChannelWidth(double discharge) { return 4.0 * std::pow(discharge, 0.5); }
double RiverChannelDepth(double discharge) { return 0.3 * std::pow(discharge, 0.4); }

double RiverMeanSpeed(const RiverPath& path) {
    return path.width > 0 && path.depth > 0 ? path.discharge / (path.width * path.depth) : 0.0;
}

namespace {

double BankWidth(const RiverSettings& river, const RiverPath& path) {
    return river.bankWidth > 0 ? river.bankWidth : path.width;
}

/// The downstream direction (horizontal unit vector) at segment s of `path`: from the first
/// point half a channel width upstream of its start to the first half a width downstream (D8
/// steps turn by 45 degrees; a width smooths them), clamped to the path's ends.
std::array<double, 2> DownstreamAt(const RiverPath& path, size_t s) {
    const auto& p = path.points;
    const double half = 0.5 * path.width;
    auto away = [&](size_t k, size_t from) {
        return std::hypot(p[k][0] - p[from][0], p[k][1] - p[from][1]) >= half;
    };
    size_t up = s, down = s + 1;
    while (up > 0 && !away(up, s)) --up;
    while (down + 1 < p.size() && !away(down, s + 1)) ++down;
    const double ex = p[down][0] - p[up][0], ey = p[down][1] - p[up][1];
    const double len = std::max(std::hypot(ex, ey), 1e-12);
    return {ex / len, ey / len};
}

/// Marks the columns within reach of one segment a -> b of `path` (round ends, so the joints of
/// a D8 path's segments are covered; the channel, not the banks, stops square at the path's
/// start); `nearest` keeps, per column, the distance to the nearest channel segment seen so far.
void MarkSegment(const RiverPath& path, size_t s, double bank, const ColumnGrid& g,
                 RiverCorridor& c, std::vector<float>& nearest) {
    const std::array<double, 2> flow = DownstreamAt(path, s);
    const double speed = RiverMeanSpeed(path);
    const auto& a = path.points[s];
    const auto& b = path.points[s + 1];
    const double half = 0.5 * path.width, reach = half + bank;
    const double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
    auto column = [](double v, double v0, double dv) { return (v - v0) / dv; };
    const double ia = column(std::min(a[0], b[0]) - reach, g.x0, g.dx);
    const double ib = column(std::max(a[0], b[0]) + reach, g.x0, g.dx);
    const double ja = column(std::min(a[1], b[1]) - reach, g.y0, g.dy);
    const double jb = column(std::max(a[1], b[1]) + reach, g.y0, g.dy);
    const int i0 = std::max(0, int(std::floor(std::min(ia, ib))));
    const int i1 = std::min(g.nx - 1, int(std::ceil(std::max(ia, ib))));
    const int j0 = std::max(0, int(std::floor(std::min(ja, jb))));
    const int j1 = std::min(g.ny - 1, int(std::ceil(std::max(ja, jb))));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const double x = g.x0 + i * g.dx, y = g.y0 + j * g.dy;
            const double t =
                len2 > 0 ? std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / len2, 0.0, 1.0) : 0.0;
            const double dist = std::hypot(x - (a[0] + t * ex), y - (a[1] + t * ey));
            if (dist > reach) continue;
            const size_t e = g.Index(i, j);
            c.corridor[e] = 1;
            // No water behind a path's start: upstream of a source it would run back out.
            const double along = (x - a[0]) * ex + (y - a[1]) * ey;
            const bool behindStart = s == 0 && len2 > 0 && along < 0;
            // Outside the channel: beyond its side, or behind its square start (the distance
            // to the start's edge: back along the path, and across beyond the half width).
            double outside = dist - half;
            if (behindStart) {
                const double len = std::sqrt(len2);
                const double across = std::fabs((x - a[0]) * ey - (y - a[1]) * ex) / len;
                outside = std::hypot(along / len, std::max(0.0, across - half));
            }
            const float surface = float(a[2] + t * (b[2] - a[2]) + path.depth);
            if (float(outside) < c.banks.outside[e]) {
                c.banks.outside[e] = float(outside);
                c.banks.water[e] = surface;
            }
            if (dist > half || behindStart || !(dist < nearest[e])) continue;
            nearest[e] = float(dist);
            c.channel[e] = 1;
            c.waterTop[e] = surface;
            c.flow[e] = {float(speed * flow[0]), float(speed * flow[1])};
        }
}

}  // namespace

RiverCorridor RiverCorridorColumns(const RiverSettings& river, const ColumnGrid& grid) {
    if (river.paths.empty())
        throw UsageError("water.fill",
                         "river needs the river's paths: an input heightfield "
                         "whose sources ResolveRiver traced");
    RiverCorridor c;
    const size_t n = size_t(grid.nx) * size_t(grid.ny);
    c.channel.assign(n, 0);
    c.corridor.assign(n, 0);
    c.waterTop.assign(n, -1e30f);
    c.flow.assign(n, {0.0f, 0.0f});
    c.banks.outside.assign(n, 1e30f);
    c.banks.water.assign(n, -1e30f);
    std::vector<float> nearest(n, 1e30f);
    for (const RiverPath& path : river.paths) {
        for (const auto& p : path.points) {
            c.highestWater = std::max(c.highestWater, p[2] + path.depth);
            c.lowestBed = std::min(c.lowestBed, p[2]);
        }
        for (size_t s = 0; s + 1 < path.points.size(); ++s)
            MarkSegment(path, s, BankWidth(river, path), grid, c, nearest);
    }
    return c;
}

std::vector<RiverInflow> RiverInflows(const RiverSettings& river, double spacing, double duration) {
    std::vector<RiverInflow> inflows;
    for (const RiverPath& path : river.paths) {
        if (!path.hasInflow || path.points.size() < 2) continue;
        RiverInflow f;
        const auto& p0 = path.points.front();
        f.x = p0[0];
        f.y = p0[1];
        f.bed = p0[2];
        // Downstream: towards the first path point at least a channel width away (D8 steps
        // turn by 45 degrees; a width smooths them), else the last.
        size_t k = 1;
        while (k + 1 < path.points.size() &&
               std::hypot(path.points[k][0] - f.x, path.points[k][1] - f.y) < path.width)
            ++k;
        const double ex = path.points[k][0] - f.x, ey = path.points[k][1] - f.y;
        const double len = std::max(std::hypot(ex, ey), 1e-9);
        f.dir = {float(ex / len), float(ey / len), 0.0f};
        f.across = std::max(1, int(std::floor(path.width / spacing)));
        f.up = std::max(1, int(std::floor(path.depth / spacing)));
        // One layer of across * up particles of spacing^3 each period: the discharge.
        const double layerVolume = double(f.across) * f.up * spacing * spacing * spacing;
        f.period = layerVolume / path.discharge;
        f.speed = spacing / f.period;
        f.layers = duration > 0 ? size_t(std::floor(duration / f.period)) : 0;
        inflows.push_back(f);
    }
    return inflows;
}

size_t RiverReserveParticles(const std::vector<RiverInflow>& inflows) {
    size_t n = 0;
    for (const RiverInflow& f : inflows) n += f.Particles();
    return n;
}

}  // namespace strata

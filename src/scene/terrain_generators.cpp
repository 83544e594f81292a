// Built-in terrains. Each is a smooth analytic shape (smoothstep-blended) so the result does not
// depend on the cell size, with heights in local metres.
#include "src/scene/terrain_generators.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "src/common/error.h"

namespace strata {

namespace {

double SmoothStep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

/// Height of a flat-topped feature of half-width w with cliff band `edge` at distance s from its
/// axis: `top` inside, `floor` outside.
double Plateau(double s, double halfWidth, double edge, double floor, double top) {
    return floor +
           (top - floor) * (1.0 - SmoothStep(halfWidth - 0.5 * edge, halfWidth + 0.5 * edge, s));
}

/// A headland: land along the far (+y) edge and a ridge running towards -y into the sea, with
/// a narrow neck between the land and a wider tip, so waves attacking both flanks cut through
/// the neck first. Steep cliffs (0.4 m band) keep the strata exposed.
double Headland(const TerrainGenerator& g, double x, double y) {
    const double cx = 0.5 * g.sizeX;
    const double landStart = 0.8 * g.sizeY;  // land: y > landStart
    const double tipEnd = 0.25 * g.sizeY;    // the ridge reaches down to here
    const double neckY = 0.6 * g.sizeY;      // the neck's centre
    // Half-width along the ridge: wide tip, narrowing to the neck, widening again to the land.
    const double t = std::clamp((y - neckY) / (0.2 * g.sizeY), -1.0, 1.0);
    const double halfWidth =
        0.5 * (g.neck + (g.width - g.neck) * (t < 0 ? SmoothStep(0, 1, -t) : SmoothStep(0, 1, t)));
    const double ridge =
        y > tipEnd ? Plateau(std::fabs(x - cx), halfWidth, 0.4, g.base, g.height) : g.base;
    const double land = Plateau(landStart - y, 0.0, 0.4, g.base, g.height);
    return std::max(ridge, land);
}

/// Sea stacks: a headland whose ridge is broken into three wide pillars joined by low saddles
/// just above the water, so the waves separate them.
double SeaStacks(const TerrainGenerator& g, double x, double y) {
    const double cx = 0.5 * g.sizeX;
    const double landStart = 0.8 * g.sizeY;
    double h = Plateau(landStart - y, 0.0, 0.4, g.base, g.height);
    for (int k = 0; k < 3; ++k) {
        const double sy = (0.25 + 0.18 * k) * g.sizeY;
        const double r = std::hypot(x - cx, y - sy);
        h = std::max(h, Plateau(r, 0.5 * g.width, 0.4, g.base, g.height));
    }
    const double spine =
        Plateau(std::fabs(x - cx), 0.5 * g.neck, 0.4, g.base, g.base + 0.55 * (g.height - g.base));
    if (y > 0.2 * g.sizeY) h = std::max(h, spine);
    return h;
}

/// A stack arch: two round stacks of diameter `width` standing in the sea along y, joined at
/// full height by a ridge of width `neck`. The waves cut through the ridge's waist first, which
/// leaves an arch between the stacks; once they cut through both stacks' waists too, the arch
/// stands on nothing and falls.
double StackArch(const TerrainGenerator& g, double x, double y) {
    const double cx = 0.5 * g.sizeX;
    const double y1 = 0.3 * g.sizeY, y2 = 0.7 * g.sizeY;
    double h = std::max(Plateau(std::hypot(x - cx, y - y1), 0.5 * g.width, 0.4, g.base, g.height),
                        Plateau(std::hypot(x - cx, y - y2), 0.5 * g.width, 0.4, g.base, g.height));
    if (y > y1 && y < y2)
        h = std::max(h, Plateau(std::fabs(x - cx), 0.5 * g.neck, 0.4, g.base, g.height));
    return h;
}

/// A mesa: a round flat-topped hill with steep sides in the middle of a flat floor.
double Mesa(const TerrainGenerator& g, double x, double y) {
    const double r = std::hypot(x - 0.5 * g.sizeX, y - 0.5 * g.sizeY);
    return Plateau(r, 0.5 * g.width, 0.6, g.base, g.height);
}

/// A canyon: a plateau cut by a straight channel of width `width` along x.
double Canyon(const TerrainGenerator& g, double /*x*/, double y) {
    const double s = std::fabs(y - 0.5 * g.sizeY);
    return g.height -
           (g.height - g.base) * (1.0 - SmoothStep(0.5 * g.width - 0.3, 0.5 * g.width + 0.3, s));
}

/// A river bed: a gently sinuous channel along x with sloping banks.
double RiverBed(const TerrainGenerator& g, double x, double y) {
    const double centre = 0.5 * g.sizeY + 0.12 * g.sizeY * std::sin(2 * M_PI * x / g.sizeX);
    const double s = std::fabs(y - centre);
    return g.base + (g.height - g.base) * SmoothStep(0.5 * g.width, 0.5 * g.width + 3.0, s);
}

using Shape = double (*)(const TerrainGenerator&, double, double);
struct Kind {
    const char* name;
    Shape shape;
};
constexpr Kind kKinds[] = {{"headland", Headland},    {"sea-stacks", SeaStacks},
                           {"stack-arch", StackArch}, {"mesa", Mesa},
                           {"canyon", Canyon},        {"river-bed", RiverBed}};

}  // namespace

const char* const* TerrainGeneratorKinds() {
    static const char* const names[] = {"headland", "sea-stacks", "stack-arch", "mesa",
                                        "canyon",   "river-bed",  nullptr};
    return names;
}

Heightfield GenerateTerrain(const TerrainGenerator& g, uint32_t /*seed*/) {
    Shape shape = nullptr;
    std::string known;
    for (const Kind& k : kKinds) {
        if (g.kind == k.name) shape = k.shape;
        known += std::string(known.empty() ? "" : ", ") + k.name;
    }
    if (!shape)
        throw UsageError("terrain.generator",
                         "unknown terrain generator '" + g.kind + "' (known: " + known + ")");
    if (!(g.cellSize > 0) || !(g.sizeX > 2 * g.cellSize) || !(g.sizeY > 2 * g.cellSize))
        throw UsageError("terrain.cell_size", "terrain size must span at least two cells");
    Heightfield hf;
    hf.width = int(std::lround(g.sizeX / g.cellSize)) + 1;
    hf.height = int(std::lround(g.sizeY / g.cellSize)) + 1;
    hf.cellSizeX = hf.cellSizeY = g.cellSize;
    // A local frame without a CRS: pixel centres at x = col * cell, y = (height - 1 - row) *
    // cell, so terrain_before.tif read back as an input has the generator's cell size.
    hf.geo.hasGeotransform = true;
    hf.geo.geotransform = {-0.5 * g.cellSize, g.cellSize, 0.0, (hf.height - 0.5) * g.cellSize, 0.0,
                           -g.cellSize};
    hf.z.resize(hf.CellCount());
    hf.valid.assign(hf.CellCount(), 1);
    hf.sourceDataType = "Float32";
    for (int row = 0; row < hf.height; ++row)
        for (int col = 0; col < hf.width; ++col) {
            const double x = col * g.cellSize, y = (hf.height - 1 - row) * g.cellSize;
            hf.z[hf.Index(col, row)] = float(shape(g, x, y));
        }
    return hf;
}

}  // namespace strata

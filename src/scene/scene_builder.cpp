// Sampling a scene: classify the rock lattice, keep rock within reach of the water, fill the
// water, add the box walls, and map the preset's forces onto the core's driving forces.
#include "src/scene/scene_builder.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <deque>
#include <sstream>

#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/params/param_table.h"
#include "src/scene/height_closure.h"
#include "src/scene/hydrostatic_start.h"
#include "src/scene/lattice.h"
#include "src/scene/river_corridor.h"
#include "src/scene/still_water_columns.h"

namespace strata {

double SampleHeight(const Heightfield& hf, double x, double y) {
    const double fc = x / hf.cellSizeX, fr = (hf.height - 1) - y / hf.cellSizeY;
    if (fc < 0 || fr < 0 || fc > hf.width - 1 || fr > hf.height - 1) return NAN;
    const int c0 = std::min(int(fc), hf.width - 2), r0 = std::min(int(fr), hf.height - 2);
    const double tc = fc - c0, tr = fr - r0;
    for (int dr = 0; dr < 2; ++dr)
        for (int dc = 0; dc < 2; ++dc)
            if (!hf.IsValid(c0 + dc, r0 + dr)) return NAN;
    const double a = hf.At(c0, r0), b = hf.At(c0 + 1, r0);
    const double c = hf.At(c0, r0 + 1), d = hf.At(c0 + 1, r0 + 1);
    return (a * (1 - tc) + b * tc) * (1 - tr) + (c * (1 - tc) + d * tc) * tr;
}

namespace {

constexpr uint8_t kFar = 255;

/// "0.3 m": six significant digits, as a stream writes a double.
std::string FormatMetres(double m) { return FormatNumber(m, 6) + " m"; }

/// The lattice, and for every simulated voxel its (26-connected, Chebyshev) distance in voxels:
/// for rock, to the nearest open voxel; for open voxels, to the nearest rock.
struct Classified {
    RockLattice lattice;
    std::vector<uint8_t> distance;  ///< nx * ny * simTopK
    int erodeVoxels = 0;            ///< erosion depth in voxels
    /// Per column: the water's surface under still water (water.level) or in a river's channel
    /// (RiverCorridor::waterTop); waterHigh is the highest of them.
    std::vector<float> waterTop;
    double waterHigh = 0.0;
    bool river = false;  ///< water.fill = river
    /// Per column: the top of a river's levee (RiverBanks::LeveeTop, two fluid spacings thick,
    /// the splash height above the water beside it), -1e30 where none stands.
    std::vector<float> leveeTop;
    std::vector<std::array<float, 2>> flow;  ///< a river's starting velocity per column
};

/// Multi-source BFS from the open (non-rock) simulated voxels into the rock, `maxLevel` deep:
/// a rock voxel's distance is its 26-connected (Chebyshev) step count to the nearest open voxel,
/// which never exceeds the Euclidean distance, so at least erosion_depth of rock is sampled.
/// Open voxels get 0, rock beyond maxLevel kFar.
std::vector<uint8_t> DistanceIntoRock(const RockLattice& L, int maxLevel) {
    const int nz = L.simTopK;
    std::vector<uint8_t> distance(size_t(L.nx) * L.ny * nz, kFar);
    // Only open voxels next to rock start a path into it, so only they are queued (the wetted
    // surface, not the whole water and air volume at 8 bytes a voxel): (i, j, k) touches rock
    // when the voxel below it lies under the highest surface of its 3 x 3 columns. Only
    // columns water can reach start a path: rock beside a dry valley no water enters is not
    // sampled.
    std::vector<float> highestNear(L.surface.size());
    for (int j = 0; j < L.ny; ++j)
        for (int i = 0; i < L.nx; ++i) {
            float h = -FLT_MAX;
            for (int b = std::max(j - 1, 0); b <= std::min(j + 1, L.ny - 1); ++b)
                for (int a = std::max(i - 1, 0); a <= std::min(i + 1, L.nx - 1); ++a)
                    h = std::max(h, L.surface[L.Column(a, b)]);
            highestNear[L.Column(i, j)] = h;
        }
    std::deque<size_t> queue;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < L.ny; ++j)
            for (int i = 0; i < L.nx; ++i) {
                if (L.Rock(i, j, k)) continue;
                distance[L.Voxel(i, j, k)] = 0;
                if (L.reachable[L.Column(i, j)] && L.Z(k - 1) < highestNear[L.Column(i, j)])
                    queue.push_back(L.Voxel(i, j, k));
            }
    while (!queue.empty()) {
        const size_t v = queue.front();
        queue.pop_front();
        const int dv = distance[v];
        if (dv >= maxLevel) continue;
        const int i = int(v % L.nx), j = int((v / L.nx) % L.ny), k = int(v / (size_t(L.nx) * L.ny));
        for (int dk = -1; dk <= 1; ++dk)
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    const int a = i + di, b = j + dj, e = k + dk;
                    if (a < 0 || b < 0 || e < 0 || a >= L.nx || b >= L.ny || e >= nz) continue;
                    const size_t w = L.Voxel(a, b, e);
                    if (distance[w] != kFar || !L.Rock(a, b, e)) continue;
                    distance[w] = uint8_t(dv + 1);
                    queue.push_back(w);
                }
    }
    return distance;
}

/// Refuses the settings no scene can be built with, rock lattice spacing d: a spacing that is
/// not positive, a value outside its parameter's range (CheckRanges: a configuration made in
/// code; the parser refuses them in presets and --set), rock too coarse for the water's grid.
void CheckSimSettings(const SceneConfig& config, double d) {
    const SimSettings& sim = config.sim;
    if (!(d > 0)) throw UsageError("sim.spacing", "particle spacing must be positive");
    CheckRanges(config);
    // The rock's components bond face neighbours (and rock touching the walls) through the
    // water's neighbour grid, whose cells are a support radius h = 2 sim.spacing wide.
    const ComponentParams reach = FaceConnectedRock(float(d), float(sim.spacing));
    if (std::max(reach.rockRadius, reach.wallReach) > 2.0 * sim.spacing)
        throw UsageError("sim.solute_spacing",
                         "rock spacing " + FormatMetres(d) + " is more than 1.67 x sim.spacing " +
                             FormatMetres(sim.spacing) +
                             ": rock neighbours would lie beyond the water's neighbour cells");
}

/// The lattice's columns over `terrain` at spacing d: nx, ny and the surface height of each
/// (plus `heightOffset`), nodata columns closed (CloseInvalidHeights). Returns the lowest and
/// the highest valid height sampled.
std::pair<double, double> SampleColumns(RockLattice& L, const Heightfield& terrain, double d,
                                        double heightOffset) {
    const double sizeX = (terrain.width - 1) * terrain.cellSizeX;
    const double sizeY = (terrain.height - 1) * terrain.cellSizeY;
    L.spacing = d;
    L.nx = int(std::floor(sizeX / d));
    L.ny = int(std::floor(sizeY / d));
    if (L.nx < 4 || L.ny < 4)
        throw UsageError("sim.spacing", "the terrain spans fewer than 4 particles: spacing " +
                                            std::to_string(d) + " m is too coarse");
    L.surface.resize(size_t(L.nx) * L.ny);
    double lo = 1e30, hi = -1e30;
    for (int j = 0; j < L.ny; ++j)
        for (int i = 0; i < L.nx; ++i) {
            const double s = SampleHeight(terrain, L.X(i), L.Y(j)) + heightOffset;
            L.surface[L.Column(i, j)] = float(s);
            if (s == s) lo = std::min(lo, s), hi = std::max(hi, s);
        }
    if (lo > hi) throw Error(terrain.sourcePath, "the terrain has no valid heights to sample");
    L.closed = CloseInvalidHeights(L.surface, L.nx, L.ny);
    return {lo, hi};
}

Classified Classify(const SceneConfig& config, const Heightfield& terrain) {
    Classified c;
    RockLattice& L = c.lattice;
    const double d = config.SoluteSpacing();
    CheckSimSettings(config, d);
    auto [lo, hi] = SampleColumns(L, terrain, d, config.input.heightOffset);
    c.river = config.water.fill == "river";
    std::optional<GridColumn> lake;
    if (config.water.fill == "lake" && config.water.lakeXY)  // the column holding the seed
        lake = GridColumn{int(std::floor((*config.water.lakeXY)[0] / d)),  // X(i) = (i + 1/2) d
                          int(std::floor((*config.water.lakeXY)[1] / d))};
    // A river: only the channel and its banks, the slab's top a splash height above the
    // highest water; still water: every column it reaches.
    WaterColumns w =
        SceneWaterColumns(config, L.surface, ColumnGrid{L.nx, L.ny, 0.5 * d, 0.5 * d, d, d}, lake);
    L.wet = std::move(w.wet);
    L.reachable = std::move(w.reachable);
    c.waterTop = std::move(w.top);
    c.waterHigh = w.highest;
    c.flow = std::move(w.flow);
    const double ceiling = w.highest + config.water.splashHeight;
    if (c.river) {
        c.leveeTop.resize(L.surface.size());
        for (size_t e = 0; e < L.surface.size(); ++e)
            c.leveeTop[e] =
                w.banks.LeveeShare(e, RiverLeveeThickness(config.sim.spacing), 0.0) > 0
                    ? float(w.banks.LeveeTop(e, L.surface[e], config.water.splashHeight))
                    : -1e30f;
        lo = 1e30;
        for (size_t e = 0; e < L.surface.size(); ++e)
            if (L.reachable[e]) lo = std::min(lo, double(L.surface[e]));
        if (!(lo < 1e30))
            throw Error("water.river_width",
                        "the river's corridor covers no column of the "
                        "rock lattice: widen it or refine sim.spacing");
    } else {
        lo = std::min(lo, config.water.level);
    }
    L.zLow = lo - config.sim.erosionDepth - 3 * d;
    L.nz = int(std::ceil((std::max(hi, ceiling) - L.zLow) / d)) + 1;
    L.simTopK = std::clamp(int(std::ceil((ceiling - L.zLow) / d)), 0, L.nz);
    c.erodeVoxels = int(std::ceil(config.sim.erosionDepth / d - 1e-6));
    const double voxels = double(L.nx) * L.ny * L.simTopK;
    if (voxels > 2e9) throw Error("sim.spacing", "the rock lattice is too large: coarsen spacing");

    c.distance = DistanceIntoRock(L, c.erodeVoxels + 2);
    return c;
}

/// The lowest terrain of the lattice columns within `radius` of (x, y), clamped to the lattice.
double LowestSurfaceNear(const RockLattice& L, double x, double y, double radius) {
    const int i0 = std::clamp(int(std::floor((x - radius) / L.spacing)), 0, L.nx - 1);
    const int i1 = std::clamp(int(std::floor((x + radius) / L.spacing)), 0, L.nx - 1);
    const int j0 = std::clamp(int(std::floor((y - radius) / L.spacing)), 0, L.ny - 1);
    const int j1 = std::clamp(int(std::floor((y + radius) / L.spacing)), 0, L.ny - 1);
    float lowest = FLT_MAX;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) lowest = std::min(lowest, L.surface[L.Column(i, j)]);
    return lowest;
}

/// True when no rock voxel centre lies closer than `clearance` to x.
bool ClearOfRock(const RockLattice& L, Vec3 x, double clearance) {
    const int r = int(std::ceil(clearance / L.spacing));
    const int ci = int(std::floor(x.x / L.spacing)), cj = int(std::floor(x.y / L.spacing));
    const int ck = int(std::floor((x.z - L.zLow) / L.spacing));
    for (int k = ck - r; k <= ck + r; ++k)
        for (int j = cj - r; j <= cj + r; ++j)
            for (int i = ci - r; i <= ci + r; ++i) {
                if (i < 0 || j < 0 || k < 0 || i >= L.nx || j >= L.ny || k >= L.nz) continue;
                if (!L.Rock(i, j, k)) continue;
                const double dx = L.X(i) - x.x, dy = L.Y(j) - x.y, dz = L.Z(k) - x.z;
                if (dx * dx + dy * dy + dz * dz < clearance * clearance * 0.999) return false;
            }
    return true;
}

Vec3 Direction(double degreesFromY) {
    const double a = degreesFromY * M_PI / 180.0;
    return {float(std::sin(a)), float(std::cos(a)), 0.0f};
}

/// Where one walk of the scene goes: the counts always, the particles (and the lattice voxel
/// each stands for) only when `p` is set.
struct SampleOutput {
    SceneEstimate& e;
    HostParticles* p = nullptr;
    std::vector<int>* voxelOf = nullptr;
};

/// Rock: the lattice's voxels within reach of the water, erodible or a fixed shell below.
void SampleRock(const Classified& c, const StrataModel& strata, SampleOutput& out) {
    const RockLattice& L = c.lattice;
    for (int k = 0; k < L.simTopK; ++k)
        for (int j = 0; j < L.ny; ++j)
            for (int i = 0; i < L.nx; ++i) {
                if (!L.Rock(i, j, k)) continue;
                const int dist = c.distance[L.Voxel(i, j, k)];
                if (dist == kFar) continue;
                const float s = L.surface[L.Column(i, j)];
                const int layer = strata.LayerAt(L.X(i), L.Y(j), L.Z(k), s);
                const LayerSpec& spec = strata.layers()[size_t(layer)];
                const bool erodible = spec.erodible && !L.closed[L.Column(i, j)];
                const bool active = erodible && dist <= c.erodeVoxels;
                const bool shell = !active && dist <= (erodible ? c.erodeVoxels + 2 : 2);
                if (!active && !shell) continue;
                (active ? out.e.solute : out.e.shell) += 1;
                if (!out.p) continue;
                // Shell particles are fixed rock that never dissolves (kFixedRockActivation):
                // they close the sampled band from below with the same volume weighting as the
                // solute, and anchor the rock's components.
                out.p->Add({float(L.X(i)), float(L.Y(j)), float(L.Z(k))}, ParticleKind::Solute,
                           layer, active ? float(spec.activationEnergy) : kFixedRockActivation);
                out.voxelOf->push_back(int(L.Voxel(i, j, k)));
            }
}

/// The fluid lattice: spacing df, fx x fy cells over the rock lattice and fz from its floor
/// up to the water level.
struct FluidLattice {
    double df = 0.0;
    int fx = 0, fy = 0, fz = 0;
};

FluidLattice FluidLatticeOf(const SceneConfig& config, const Classified& c) {
    const RockLattice& L = c.lattice;
    FluidLattice f;
    f.df = config.sim.spacing;
    const double sizeX = L.nx * L.spacing, sizeY = L.ny * L.spacing;
    // Whole fluid cells across the rock lattice and up to the water's surface. At df = ds the
    // extent is nx ds exactly and nx ds / df may round to nx - 1e-14: floor() then dropped a
    // whole strip of water (432 particles, 4 % of a Jacksboro window's sea, when the auto
    // spacing moved by 2e-7). A cell within 1e-6 of fitting is one.
    constexpr double kCellTolerance = 1e-6;
    f.fx = int(std::floor(sizeX / f.df + kCellTolerance));
    f.fy = int(std::floor(sizeY / f.df + kCellTolerance));
    f.fz = std::max(0, int(std::floor((c.waterHigh - L.zLow) / f.df + kCellTolerance)));
    return f;
}

/// Water: the fluid lattice below the water's surface (the level, or a river's channel), clear
/// of rock. A fluid particle stands
/// for the cell of half a fluid spacing about it and a rock particle for half a solute
/// spacing, so water keeps (df + ds) / 2 from rock centres and the two fill the space
/// without overlap or gap at any solute spacing (one spacing when they are equal, as the
/// walls are). A finer solute at a clearance of df left a void of (df - ds) / 2 between
/// water and rock; a coarser one overlapped the water's cells.
void SampleWater(const Classified& c, const FluidLattice& f, SampleOutput& out) {
    const RockLattice& L = c.lattice;
    const double df = f.df;
    const double clearance = 0.5 * (df + L.spacing);
    for (int k = 0; k < f.fz; ++k)
        for (int j = 0; j < f.fy; ++j)
            for (int i = 0; i < f.fx; ++i) {
                const Vec3 x{float((i + 0.5) * df), float((j + 0.5) * df),
                             float(L.zLow + (k + 0.5) * df)};
                const int ci = std::min(int(x.x / L.spacing), L.nx - 1);
                const int cj = std::min(int(x.y / L.spacing), L.ny - 1);
                const float s = L.surface[L.Column(ci, cj)];
                if (!L.wet[L.Column(ci, cj)] || x.z < s || !(x.z < c.waterTop[L.Column(ci, cj)]) ||
                    !ClearOfRock(L, x, clearance))
                    continue;
                out.e.fluid += 1;
                if (!out.p) continue;
                out.p->Add(x, ParticleKind::Fluid);
                if (c.river) {  // a river starts running (RiverMeanSpeed)
                    const std::array<float, 2>& v = c.flow[L.Column(ci, cj)];
                    out.p->vel.back() = MakeVec4({v[0], v[1], 0.0f}, 0.0f);
                }
                out.voxelOf->push_back(-1);
            }
}

/// The simulated box's top: simTopK rock-lattice layers above the lattice floor.
double Ceiling(const RockLattice& L) { return L.zLow + L.simTopK * L.spacing; }

/// A river's levees: wall particles on the fluid lattice's points of the levee columns, from
/// the terrain ((df + ds) / 2 clear of rock, as SampleWater keeps water) up to the levee's top,
/// so the channel holds water deeper than its natural banks (RiverBanks).
void SampleLevees(const Classified& c, const FluidLattice& f, SampleOutput& out) {
    const RockLattice& L = c.lattice;
    const double df = f.df;
    const double clearance = 0.5 * (df + L.spacing);
    const int fz = int(std::floor((Ceiling(L) - L.zLow) / df));
    for (int k = 0; k < fz; ++k)
        for (int j = 0; j < f.fy; ++j)
            for (int i = 0; i < f.fx; ++i) {
                const Vec3 x{float((i + 0.5) * df), float((j + 0.5) * df),
                             float(L.zLow + (k + 0.5) * df)};
                const size_t col = L.Column(std::min(int(x.x / L.spacing), L.nx - 1),
                                            std::min(int(x.y / L.spacing), L.ny - 1));
                if (!(x.z < c.leveeTop[col]) || x.z < L.surface[col] ||
                    !ClearOfRock(L, x, clearance))
                    continue;
                out.e.boundary += 1;
                if (!out.p) continue;
                out.p->Add(x, ParticleKind::Boundary);
                out.voxelOf->push_back(-1);
            }
}

/// A river's inflows: every particle they emit during the run, as inactive reserve at its slot
/// of the source's cross-section (across the flow, then up from the bed or the terrain,
/// whichever is higher, (df + ds) / 2 clear of it, as SampleWater keeps water from rock), with
/// the inflow's velocity and its emission time in dissolvedAt (RiverExchangeAt).
void SampleReserve(const SceneConfig& config, const Classified& c, double df, SampleOutput& out) {
    const RockLattice& L = c.lattice;
    const double duration = config.sim.dissolution ? config.sim.duration : 0.0;
    for (const RiverInflow& f : RiverInflows(config.water.river, df, duration)) {
        out.e.reserve += f.Particles();
        if (!out.p) continue;
        const Vec3 normal{-f.dir.y, f.dir.x, 0.0f};
        for (int a = 0; a < f.across; ++a) {
            const double offset = (a - 0.5 * (f.across - 1)) * df;
            const double x = f.x + offset * normal.x, y = f.y + offset * normal.y;
            const int ci = std::clamp(int(std::floor(x / L.spacing)), 0, L.nx - 1);
            const int cj = std::clamp(int(std::floor(y / L.spacing)), 0, L.ny - 1);
            const double base =
                std::max(f.bed, double(L.surface[L.Column(ci, cj)])) + 0.5 * (df + L.spacing);
            for (int u = 0; u < f.up; ++u)
                for (size_t layer = 0; layer < f.layers; ++layer) {
                    out.p->Add({float(x), float(y), float(base + u * df)}, ParticleKind::Reserve);
                    out.p->vel.back() = MakeVec4(float(f.speed) * f.dir, 0.0f);
                    out.p->dissolvedAt.back() = float(double(layer + 1) * f.period);
                    out.voxelOf->push_back(-1);
                }
        }
    }
}

/// The axes a periodic current runs along (forces.periodic, by the current's direction).
struct PeriodicAxes {
    bool x = false, y = false;
};

PeriodicAxes PeriodicAxesOf(const SceneConfig& config) {
    const Vec3 dir = Direction(config.forces.currentDirection);
    PeriodicAxes a;
    if (config.water.fill == "river") return a;  // the river leaves through its outflow
    a.x = config.forces.periodic && std::fabs(dir.x) > 0.5f;
    a.y = config.forces.periodic && std::fabs(dir.y) > 0.5f;
    return a;
}

/// The simulated box: the fluid lattice's extent, from the lattice floor to the ceiling.
Box SimulationDomain(const RockLattice& L, const FluidLattice& f) {
    const double ceiling = Ceiling(L);
    return Box{{0.0f, 0.0f, float(L.zLow)},
               {float(f.fx * f.df), float(f.fy * f.df), float(ceiling)}};
}

/// Box walls, two fluid spacings thick, open at the top and along periodic axes.
void SampleWalls(const Classified& c, double df, const Box& domain, PeriodicAxes periodic,
                 SampleOutput& out) {
    const RockLattice& L = c.lattice;
    WallFaces faces;
    faces.xLo = faces.xHi = !periodic.x;
    faces.yLo = faces.yHi = !periodic.y;
    HostParticles walls;
    AddBoxWalls(walls, domain, float(df), 2, faces);
    // Walls buried deeper under the terrain than water can ever reach (the erodible band, then
    // a kernel radius and the water's clearance) never meet it: they are left out. Without
    // this the floor under a whole DEM outnumbered the water 1000 to 1.
    const double reach = WaterReachBelowSurface(c.erodeVoxels, L.spacing, df);
    for (size_t w = 0; w < walls.size(); ++w) {
        const Vec4 x = walls.pos[w];
        if (x.z < LowestSurfaceNear(L, x.x, x.y, 2.0 * df) - reach) continue;
        out.e.boundary += 1;
        if (!out.p) continue;
        out.p->Add(Xyz(x), ParticleKind::Boundary);
        out.voxelOf->push_back(-1);
    }
}

/// Each inflow's buffer in the river's column codes (2 + k): the columns from half a spacing
/// behind its slots to 1.5 spacings ahead, across its width, with its velocity. At most 253
/// inflows fit the byte codes (ResolveRiver allows 64).
void MarkInflowBuffers(SimulationConfig& sc, const SceneConfig& config, const RockLattice& L,
                       double df) {
    const std::vector<RiverInflow> inflows =
        RiverInflows(config.water.river, df, config.sim.dissolution ? config.sim.duration : 0.0);
    for (size_t k = 0; k < inflows.size() && k < 253; ++k) {
        const RiverInflow& f = inflows[k];
        sc.riverInflowVelocity.push_back(MakeVec4(float(f.speed) * f.dir, 0.0f));
        const double half = 0.5 * f.across * df, reach = 1.5 * df + half;
        const int i0 = std::max(0, int(std::floor((f.x - reach) / L.spacing)));
        const int i1 = std::min(L.nx - 1, int(std::floor((f.x + reach) / L.spacing)));
        const int j0 = std::max(0, int(std::floor((f.y - reach) / L.spacing)));
        const int j1 = std::min(L.ny - 1, int(std::floor((f.y + reach) / L.spacing)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const double dx = L.X(i) - f.x, dy = L.Y(j) - f.y;
                const double along = dx * f.dir.x + dy * f.dir.y;
                const double across = -dx * f.dir.y + dy * f.dir.x;
                if (along < -0.5 * df || along > 1.5 * df || std::fabs(across) > half) continue;
                sc.riverColumns[L.Column(i, j)] = uint8_t(2 + k);
            }
    }
}

/// The core's settings for the sampled particles `p`: SPH and dissolution from the preset,
/// the water's hydrostatic start, and the preset's forces mapped onto the driving forces.
void ConfigureEngine(SimulationConfig& sc, HostParticles& p, const SceneConfig& config,
                     const RockLattice& L, const FluidLattice& f, const Box& domain,
                     PeriodicAxes periodic) {
    const double df = f.df;
    sc.sph = MakeSphParams(float(df), float(config.sim.maxSpeed), domain);
    sc.sph.viscosity = float(config.sim.viscosity);
    sc.sph.viscosityAlpha = float(config.sim.artificialViscosity);
    sc.sph.wallViscosity = float(config.sim.viscosity);
    sc.sph.cflNumber = float(config.sim.cfl);
    sc.sph.dtMax = float(config.sim.dtMax);
    sc.sph.solver = config.sim.solver;
    sc.sph.periodicX = periodic.x;
    sc.sph.periodicY = periodic.y;
    sc.dissolution.enabled = config.sim.dissolution;
    sc.dissolution.soluteSpacing = float(L.spacing);
    sc.dissolution.epsilon = float(config.sim.epsilon);
    sc.dissolution.model = config.sim.dissolutionModel;
    sc.dissolution.rate = float(config.sim.dissolutionRate);
    if (config.sim.faceFilterRadius > 0)
        sc.dissolution.faceFilter = MakeKernelConstants(float(config.sim.faceFilterRadius));
    // Water at rest under its own weight from the first step (not at rho0 and p = 0, which
    // free-falls for ~2H/c0 and rings): the lattice's top face is the still surface.
    // A river's water has no one still surface: it starts at the rest density and settles.
    const bool river = config.water.fill == "river";
    if (!river) CompressToHydrostaticRest(p, sc.sph, float(L.zLow + f.fz * df), float(L.spacing));
    if (river) {
        sc.forces.openRiver.enabled = true;
        sc.forces.openRiver.drainBand = float(df);
        sc.forces.openRiver.columnsX = L.nx;
        sc.forces.openRiver.columnsY = L.ny;
        sc.forces.openRiver.columnSize = float(L.spacing);
        sc.riverColumns = L.reachable;  // the corridor: channel and banks
        MarkInflowBuffers(sc, config, L, df);
    }
    if (config.forces.waveAmplitude > 0) {
        sc.forces.waves.enabled = true;
        sc.forces.waves.region = domain;
        sc.forces.waves.direction = Direction(config.forces.waveDirection);
        sc.forces.waves.amplitude = float(config.forces.waveAmplitude);
        sc.forces.waves.period = float(config.forces.wavePeriod);
    }
    if (config.forces.currentAcceleration > 0 && !river) {  // a river runs downhill
        const Vec3 dir = Direction(config.forces.currentDirection);
        sc.forces.current.enabled = true;
        sc.forces.current.region = domain;
        sc.forces.current.acceleration = float(config.forces.currentAcceleration) * dir;
        sc.forces.current.targetSpeed = float(config.forces.currentSpeed);
    }
}

/// The engine's neighbour-grid cells (of side 2 df) over the lattice, two more each way.
size_t EngineCells(const RockLattice& L, double df) {
    const double sizeX = L.nx * L.spacing, sizeY = L.ny * L.spacing;
    const double ceiling = Ceiling(L);
    const double h = 2.0 * df;
    return size_t(std::ceil(sizeX / h + 2) * std::ceil(sizeY / h + 2) *
                  std::ceil((ceiling - L.zLow) / h + 2));
}

/// Walks the scene once; with `out` set it also makes the particles.
SceneEstimate Sample(const SceneConfig& config, const Classified& c, const StrataModel& strata,
                     BuiltScene* out) {
    const RockLattice& L = c.lattice;
    SceneEstimate e;
    SampleOutput o{e, out ? &out->particles : nullptr,
                   out ? &out->lattice.voxelOfParticle : nullptr};
    SampleRock(c, strata, o);
    const FluidLattice f = FluidLatticeOf(config, c);
    SampleWater(c, f, o);
    const PeriodicAxes periodic = PeriodicAxesOf(config);
    const Box domain = SimulationDomain(L, f);
    // A river has no box walls: it leaves through its open faces; its banks are rock, raised
    // by levee walls where they lie below its water.
    if (c.river) {
        SampleLevees(c, f, o);
        SampleReserve(config, c, f.df, o);
    } else {
        SampleWalls(c, f.df, domain, periodic, o);
    }
    if (out) ConfigureEngine(out->sim, out->particles, config, L, f, domain, periodic);
    const size_t cells = EngineCells(L, f.df);
    e.bytes = EngineBytes(e.Total(), cells, config.sim.solver,
                          config.sim.faceFilterRadius > 2.0 * f.df, BodiesMayMove(config.sim));
    return e;
}

}  // namespace

StrataModel MakeStrata(const SceneConfig& config, const RasterTopLoader& rasterTops,
                       bool approximate) {
    std::vector<LayerSpec> layers = config.layers;
    if (approximate && !rasterTops)
        for (LayerSpec& l : layers)
            if (l.topKind == LayerTopKind::Raster) l.topKind = LayerTopKind::FromAbove;
    StrataModel m(layers, config.seed);
    for (int i = 0; i < m.count(); ++i) {
        const LayerSpec& l = m.layers()[size_t(i)];
        if (l.topKind != LayerTopKind::Raster) continue;
        if (!rasterTops)
            throw Error(l.presetKey + ".top_raster",
                        "raster layer tops need GDAL (this build is STRATA_CORE_ONLY)");
        m.SetRasterTop(i, rasterTops(l));
    }
    return m;
}

SceneEstimate EstimateScene(const SceneConfig& config, const Heightfield& terrain) {
    const Classified c = Classify(config, terrain);
    return Sample(config, c, MakeStrata(config, {}, true), nullptr);
}

BuiltScene BuildScene(const SceneConfig& config, const Heightfield& terrain, Backend backend,
                      size_t memoryLimit, const RasterTopLoader& rasterTops) {
    Classified c = Classify(config, terrain);
    BuiltScene scene;
    scene.strata = MakeStrata(config, rasterTops, false);
    const RockLattice& L = c.lattice;
    auto surfaceAt = [&](double x, double y) {
        const int i = std::clamp(int(x / L.spacing), 0, L.nx - 1);
        const int j = std::clamp(int(y / L.spacing), 0, L.ny - 1);
        const float s = L.surface[L.Column(i, j)];
        return s == s ? double(s) : 0.0;
    };
    const double sizeX = L.nx * L.spacing, sizeY = L.ny * L.spacing;
    const double step = std::max(L.spacing, std::max(sizeX, sizeY) / 64.0);
    scene.strata.CheckOrdering(surfaceAt, sizeX, sizeY, step);
    scene.thinLayers = scene.strata.ThinLayers(surfaceAt, sizeX, sizeY, step, L.spacing);

    scene.counts = Sample(config, c, scene.strata, nullptr);
    const size_t have = memoryLimit ? memoryLimit : AvailableMemory(backend);
    if (scene.counts.fluid == 0 && config.sim.dissolution)
        throw Error("sim.spacing",
                    "no water particle fits below water.level " + FormatMetres(config.water.level) +
                        " at sim.spacing " + FormatMetres(config.sim.spacing) +
                        ": the water there is shallower than a particle. Use a finer "
                        "sim.spacing or a higher water.level");
    if (have > 0 && scene.counts.bytes + scene.counts.Total() * 64 > have) {
        std::ostringstream m;
        m << "the scene needs " << scene.counts.Total() << " particles ("
          << scene.counts.bytes / (1 << 20) << " MiB) but " << have / (1 << 20) << " MiB "
          << (memoryLimit ? "are allowed (--max-memory)" : "are available") << " on the "
          << BackendName(backend) << " backend: coarsen sim.spacing or lower sim.erosion_depth";
        throw Error("scene", m.str());
    }
    scene.lattice = L;
    Sample(config, c, scene.strata, &scene);
    scene.sim.backend = backend;
    scene.sim.memoryLimitBytes = memoryLimit;
    scene.sim.rigidBodies = BodiesMayMove(config.sim);
    return scene;
}

}  // namespace strata

// The scene planner: the scene builder's counts, estimated per profile entry from the terrain's
// height and slope instead of per lattice voxel (see SceneBuilder's Classify and Sample).
#include "src/scene/scene_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cuda/engine.h"
#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/scene/river_corridor.h"
#include "src/scene/still_water_columns.h"

namespace strata {

namespace {

/// Host bytes per particle: the built scene's HostParticles (52 B) and the snapshot read back
/// at the end (60 B with density and pressure), the voxel index (4 B).
constexpr size_t kHostBytesPerParticle = 52 + 60 + 4;

/// out[i] = min(in[i - r .. i + r]) over a strided line of n values (the window clipped at the
/// ends), in O(n) whatever r: van Herk / Gil & Werman's block prefix and suffix minima.
void LowestInWindow(const float* in, float* out, int n, size_t stride, int r,
                    std::vector<float>& prefix, std::vector<float>& suffix) {
    const int w = 2 * r + 1, m = (n + 2 * r + w - 1) / w * w;
    prefix.resize(size_t(m));
    suffix.resize(size_t(m));
    auto padded = [&](int k) { return k >= r && k < n + r ? in[size_t(k - r) * stride] : 1e30f; };
    for (int k = 0; k < m; ++k)
        prefix[size_t(k)] = k % w == 0 ? padded(k) : std::min(prefix[size_t(k - 1)], padded(k));
    for (int k = m - 1; k >= 0; --k)
        suffix[size_t(k)] = k % w == w - 1 ? padded(k) : std::min(suffix[size_t(k + 1)], padded(k));
    for (int i = 0; i < n; ++i)
        out[size_t(i) * stride] = std::min(suffix[size_t(i)], prefix[size_t(i + 2 * r)]);
}

/// The lowest height within `r` entries (Chebyshev) of each entry: along rows, then along
/// columns with whole rows at a time (the same block minima, cache-friendly).
std::vector<float> LowestWithin(const TerrainProfile& t, const std::vector<float>& height, int r) {
    if (r <= 0) return height;
    r = std::min(r, std::max(t.nx, t.ny));
    const size_t nx = size_t(t.nx);
    std::vector<float> rows(height.size()), out(height.size()), prefix, suffix;
    for (int j = 0; j < t.ny; ++j)
        LowestInWindow(&height[t.Index(0, j)], &rows[t.Index(0, j)], t.nx, 1, r, prefix, suffix);
    const int w = 2 * r + 1, n = t.ny, m = (n + 2 * r + w - 1) / w * w;
    std::vector<float> pre(size_t(m) * nx), suf(size_t(m) * nx);
    auto padded = [&](int k, size_t i) {
        return k >= r && k < n + r ? rows[size_t(k - r) * nx + i] : 1e30f;
    };
    for (int k = 0; k < m; ++k)
        for (size_t i = 0; i < nx; ++i)
            pre[size_t(k) * nx + i] =
                k % w == 0 ? padded(k, i) : std::min(pre[size_t(k - 1) * nx + i], padded(k, i));
    for (int k = m - 1; k >= 0; --k)
        for (size_t i = 0; i < nx; ++i)
            suf[size_t(k) * nx + i] =
                k % w == w - 1 ? padded(k, i) : std::min(suf[size_t(k + 1) * nx + i], padded(k, i));
    for (int j = 0; j < n; ++j)
        for (size_t i = 0; i < nx; ++i)
            out[size_t(j) * nx + i] =
                std::min(suf[size_t(j) * nx + i], pre[size_t(j + 2 * r) * nx + i]);
    return out;
}

/// The lowest of `height` (the terrain, or its exposed part) within `reach` metres (Chebyshev)
/// of every entry: neighbouring entries' heights, or, for a reach within half an entry, the
/// entry's own slope (|dz/dx| + |dz/dy| = g drops g * reach at most).
struct LowestNear {
    const std::vector<float>& height;
    std::vector<float> neighbours;
    double subEntry = 0.0;  ///< metres of the reach inside the entry
    LowestNear(const TerrainProfile& t, const std::vector<float>& heights, double reach)
        : height(heights) {
        const double step = std::min(t.stepX, t.stepY);
        const int r = int(std::min(std::round(reach / step), 1e6));
        neighbours = LowestWithin(t, height, r);
        subEntry = r == 0 ? std::min(reach, 0.5 * step) : 0.0;
    }
    double At(const TerrainProfile& t, size_t e) const {
        return std::min(double(neighbours[e]), height[e] - t.slope[e] * subEntry);
    }
};

/// Rock lattice voxels (per column) between `below` and `above` that the builder keeps within
/// `band` voxels (Chebyshev) of an open voxel under the slab top: down to `band` voxels under
/// the lowest surface within `band` columns.
double KeptVoxels(double lowest, int band, double ds, double below, double above, double slabTop) {
    if (lowest >= slabTop) return 0.0;  // no open simulated voxel within reach
    return std::max(0.0, above - std::max(below, lowest - band * ds)) / ds;
}

std::string Mib(double bytes) {  // small scenes: 0.7 MiB, not 1
    return FormatFixed(bytes / double(1 << 20), bytes < 10.0 * double(1 << 20) ? 1 : 0) + " MiB";
}

std::string Count(double n) {
    if (n >= 1e6) return FormatNumber(n / 1e6, 3) + " M";
    if (n >= 1e4) return FormatNumber(n / 1e3, 3) + " k";
    return std::to_string(size_t(n));
}

/// Three significant digits, never in exponent form: "0.125 m", "12.5 m", "1076 m".
std::string Metres(double m) {
    const double magnitude = std::fabs(m) > 0 ? std::floor(std::log10(std::fabs(m))) : 0.0;
    return FormatFixed(m, std::clamp(2 - int(magnitude), 0, 6)) + " m";
}

/// A number for a --set suggestion: 4 significant digits, no exponent.
std::string Plain(double v) {
    std::string m = Metres(v);
    return m.substr(0, m.size() - 2);
}

}  // namespace

double ScenePlan::CpuSeconds(int threads) const {
    return ParticleSteps() * kCpuCoreSecondsPerParticleStep / std::max(threads, 1);
}

PlanLimits LimitsFor(const SceneConfig& config, Backend backend, size_t maxMemory) {
    PlanLimits l;
    l.backend = backend;
    l.maxParticles = config.sim.maxParticles > 0 ? size_t(config.sim.maxParticles)
                     : backend == Backend::Cpu   ? kCpuDefaultMaxParticles
                                                 : 0;
    l.hostBytes = maxMemory > 0 ? maxMemory : AvailableMemory(Backend::Cpu);
    l.hostBytesGiven = maxMemory > 0;
    l.deviceBytes = maxMemory > 0 && backend == Backend::Cpu ? maxMemory : AvailableMemory(backend);
    return l;
}

std::string WhyNotFits(const ScenePlan& p, const PlanLimits& l) {
    std::ostringstream m;
    if (l.maxParticles > 0 && p.counts.Total() > l.maxParticles)
        m << Count(double(p.counts.Total()))
          << " particles, above sim.max_particles = " << Count(double(l.maxParticles));
    else if (l.backend == Backend::Cuda && l.deviceBytes > 0 && p.counts.bytes > l.deviceBytes)
        m << Mib(double(p.counts.bytes)) << " on the GPU, " << Mib(double(l.deviceBytes))
          << " available";
    else if (const size_t host = p.hostBytes + (l.backend == Backend::Cpu ? p.counts.bytes : 0);
             l.hostBytes > 0 && host > l.hostBytes)
        m << Mib(double(host)) << " of host memory, " << Mib(double(l.hostBytes))
          << (l.hostBytesGiven ? " allowed (--max-memory)" : " available");
    return m.str();
}

ScenePlanner::ScenePlanner(const SceneConfig& config, const TerrainProfile& profile)
    : config_(config), profile_(profile) {
    if (config.sim.spacing > 0 && config.sim.soluteSpacing > 0)
        soluteRatio_ = config.sim.soluteSpacing / config.sim.spacing;
    // Where fixed rock begins under each entry: the top of the highest non-erodible layer
    // (all of it where the column is closed). The builder keeps only 2 voxels of fixed rock.
    const StrataModel strata = MakeStrata(config, {}, true);
    const TerrainProfile& t = profile;
    fixedTop_.resize(t.height.size());
    for (int j = 0; j < t.ny; ++j)
        for (int i = 0; i < t.nx; ++i) {
            const size_t e = t.Index(i, j);
            const double s = t.height[e];
            double top = -1e30;
            for (int l = 0; l < strata.count() && !t.closed[e]; ++l)
                if (!strata.layers()[size_t(l)].erodible)
                    top = std::max(top, l == 0 ? s : strata.TopOf(l, t.X(i), t.Y(j), s));
            fixedTop_[e] = float(t.closed[e] ? 1e30 : std::min(top, s));
        }
    // Still water as water.fill has it (the builder applies the same rule to its lattice).
    river_ = config.water.fill == "river";
    std::optional<GridColumn> lake;
    if (config.water.fill == "lake" && config.water.lakeXY)
        lake = GridColumn{int(std::lround(((*config.water.lakeXY)[0] - t.originX) / t.stepX)),
                          int(std::lround((t.originY - (*config.water.lakeXY)[1]) / t.stepY))};
    WaterColumns w = SceneWaterColumns(
        config, t.height, ColumnGrid{t.nx, t.ny, t.originX, t.originY, t.stepX, -t.stepY}, lake);
    wet_ = std::move(w.wet);
    waterTop_ = std::move(w.top);
    waterHigh_ = w.highest;
    banks_ = std::move(w.banks);
    const std::vector<uint8_t> reachable = std::move(w.reachable);
    // The lowest terrain sampled: a river's lowest corridor column (below), else as Classify.
    exposedLow_ = river_ ? 1e30 : std::min(t.lo, config.water.level);
    double volume = 0.0;
    for (size_t e = 0; e < t.height.size(); ++e)
        if (wet_[e]) {
            wetArea_ += t.area[e];
            volume += t.area[e] * (waterTop_[e] - t.height[e]);
        }
    meanWaterDepth_ = wetArea_ > 0 ? volume / wetArea_ : 0.0;
    exposedHeight_.resize(t.height.size());
    for (size_t e = 0; e < t.height.size(); ++e) {
        exposedHeight_[e] = reachable[e] ? t.height[e] : 1e30f;
        if (river_ && reachable[e]) exposedLow_ = std::min(exposedLow_, double(t.height[e]));
    }
}

double ScenePlanner::WallCount(double reach, double zLow, double slabTop, double d) const {
    const TerrainProfile& t = profile_;
    // Box walls about the fluid lattice's extent (open along a periodic current), two layers
    // thick, less those buried deeper than water can reach (as Sample leaves them out).
    const double a = config_.forces.currentDirection * M_PI / 180.0;
    const bool wallsX = !(config_.forces.periodic && std::fabs(std::sin(a)) > 0.5);
    const bool wallsY = !(config_.forces.periodic && std::fabs(std::cos(a)) > 0.5);
    double walls = 0;
    const LowestNear nearWall(t, t.height, 2.0 * d);
    auto wallLayers = [&](double lowest, double below, double above) {
        return std::max(0.0, above - std::max(below, lowest - reach)) / d;
    };
    for (int j = 0; j < t.ny; ++j)
        for (int i = 0; i < t.nx; ++i) {
            const size_t e = t.Index(i, j);
            const double lowest = nearWall.At(t, e);
            walls += t.area[e] / (d * d) * wallLayers(lowest, zLow - 2 * d, zLow);  // the floor
            const int edgesX = wallsX * ((i == 0) + (i == t.nx - 1));
            const int edgesY = wallsY * ((j == 0) + (j == t.ny - 1));
            const double side = wallLayers(lowest, zLow - 2 * d, slabTop) * 2.0 / d;  // 2 layers
            walls += (edgesX * t.stepY + edgesY * t.stepX) * side;
        }
    return walls;
}

namespace {
/// Classify's memory: heights, closure, still water, reach and the highest neighbour per column
/// (4 + 1 + 1 + 1 + 4 B), a distance byte per simulated voxel, and its queue: the open voxels
/// touching rock (~2 per column) and the kept rock (8 B each).
size_t LatticeBytes(size_t columnsX, size_t columnsY, int simLayers, double keptRock) {
    const double columns = double(columnsX) * double(columnsY);
    return size_t(columns * 11.0 + columns * simLayers + 8.0 * (2.0 * columns + keptRock));
}

/// The time step at the expected speed, fluid spacing d (Simulation::NextTimeStep's rules,
/// c0 = 10 max_speed, h = 2 d): dfsph cfl d / vmax, wcsph cfl h / (c0 + vmax), at most dt_max.
double ExpectedTimeStep(const SimSettings& sim, PressureSolver solver, double d) {
    const double h = 2.0 * d;
    const double vmax = std::max(sim.maxSpeed, 1e-3);
    const double c0 = std::max(10.0 * sim.maxSpeed, 1.0);
    const double dt =
        solver == PressureSolver::Dfsph ? sim.cfl * d / vmax : sim.cfl * h / (c0 + vmax);
    return std::min(dt, sim.dtMax);
}
}  // namespace

ScenePlan ScenePlanner::Plan(double spacing) const {
    const SceneConfig& c = config_;
    const TerrainProfile& t = profile_;
    ScenePlan p;
    const double d = spacing, ds = spacing * soluteRatio_;
    p.spacing = d;
    p.soluteSpacing = ds;
    // The lattice as Classify lays it out.
    p.columnsX = size_t(std::max(0.0, std::floor(t.sizeX / ds)));
    p.columnsY = size_t(std::max(0.0, std::floor(t.sizeY / ds)));
    const double ceiling = waterHigh_ + c.water.splashHeight;
    const double zLow = exposedLow_ - c.sim.erosionDepth - 3 * ds;
    p.simLayers = std::max(0, int(std::ceil((ceiling - zLow) / ds)));
    const double slabTop = zLow + p.simLayers * ds;
    const int erodeVoxels = int(std::ceil(c.sim.erosionDepth / ds - 1e-6));
    // Water as Sample fills it: lattice points below the still surface, (d + ds) / 2 clear of
    // rock centres (ds / 2 below the surface), so the lowest sits ~d / 2 above a flat bed.
    const int fluidLayers = std::max(0, int(std::floor((waterHigh_ - zLow) / d)));
    const double fluidTop = zLow + fluidLayers * d;
    double solute = 0, kept = 0, fluid = 0, levees = 0;
    const LowestNear nearSolute(t, exposedHeight_, erodeVoxels * ds),
        nearShell(t, exposedHeight_, (erodeVoxels + 2) * ds), nearFixed(t, exposedHeight_, 2 * ds);
    for (size_t e = 0; e < t.height.size(); ++e) {
        const double s = t.height[e], g = t.slope[e], columns = t.area[e] / (ds * ds);
        const double fixed = fixedTop_[e];
        // Erodible rock above `fixed`, fixed rock below it, each within its own band.
        const double top = std::min(s, slabTop), erodibleBottom = std::max(zLow, fixed);
        solute += columns *
                  KeptVoxels(nearSolute.At(t, e), erodeVoxels, ds, erodibleBottom, top, slabTop);
        kept += columns *
                (KeptVoxels(nearShell.At(t, e), erodeVoxels + 2, ds, erodibleBottom, top, slabTop) +
                 KeptVoxels(nearFixed.At(t, e), 2, ds, zLow, std::min(top, fixed), slabTop));
        const double clearance = 0.5 * d * std::sqrt(1.0 + g * g);
        if (river_) {  // a levee's wall from the terrain's clearance to its top, as SampleLevees
            const double share =
                banks_.LeveeShare(e, RiverLeveeThickness(d), std::min(t.stepX, t.stepY));
            const double top = std::min(slabTop, banks_.LeveeTop(e, s, c.water.splashHeight));
            levees += share * t.area[e] / (d * d) *
                      std::max(0.0, top - std::max(zLow, s + clearance)) / d;
        }
        if (wet_[e]) {
            fluid += t.area[e] / (d * d) *
                     std::max(0.0, std::min(fluidTop, double(waterTop_[e])) -
                                       std::max(zLow, s + clearance)) /
                     d;
        }
    }
    p.counts.solute = size_t(solute);
    p.counts.shell = size_t(std::max(0.0, kept - solute));
    p.counts.fluid = size_t(fluid);
    const double sizeX = double(p.columnsX) * ds, sizeY = double(p.columnsY) * ds;
    // A river has no box walls (it leaves through its open faces), but levees and a reserve
    // for its inflows.
    if (river_) {
        p.counts.boundary = size_t(levees);
        p.counts.reserve = RiverReserveParticles(
            RiverInflows(c.water.river, d, c.sim.dissolution ? c.sim.duration : 0.0));
    } else {
        p.counts.boundary =
            size_t(WallCount(WaterReachBelowSurface(erodeVoxels, ds, d), zLow, slabTop, d));
    }
    // The core's dense cell grid, as Sample sizes it.
    const double h = 2.0 * d;
    const double cells =
        std::ceil(sizeX / h + 2) * std::ceil(sizeY / h + 2) * std::ceil((slabTop - zLow) / h + 2);
    const PressureSolver solver = c.sim.solver;
    p.counts.bytes = EngineBytes(p.counts.Total(), size_t(cells), solver,
                                 c.sim.faceFilterRadius > h, BodiesMayMove(c.sim));
    p.latticeBytes = LatticeBytes(p.columnsX, p.columnsY, p.simLayers, kept);
    p.hostBytes = p.counts.Total() * kHostBytesPerParticle + p.latticeBytes;
    p.timeStep = ExpectedTimeStep(c.sim, solver, d);
    p.steps = c.sim.dissolution ? std::ceil(c.sim.duration / p.timeStep) : 0.0;
    return p;
}

std::optional<double> ScenePlanner::FinestFitting(const PlanLimits& limits, double finest) const {
    const TerrainProfile& t = profile_;
    double coarse = std::max(t.sizeX, t.sizeY) / 8.0;
    auto fits = [&](double d) { return WhyNotFits(Plan(d), limits).empty(); };
    if (!(coarse > finest) || !fits(coarse)) return std::nullopt;
    if (fits(finest)) return finest;
    double fine = finest;  // fine does not fit, coarse does: bisect in log d to 1 %
    while (coarse / fine > 1.01) {
        const double mid = std::sqrt(fine * coarse);
        (fits(mid) ? coarse : fine) = mid;
    }
    return coarse;
}

namespace {

/// Throws, saying what would flood it, when no still water lies on the terrain.
void RefuseDryTerrain(const SceneConfig& config, const TerrainProfile& profile,
                      const ScenePlanner& planner) {
    if (planner.WetArea() > 0.0) return;
    if (config.water.fill == "river")
        throw UsageError("water.river_depth",
                         "the river's channel holds no water on the terrain (its surface, the "
                         "D8 bed + the depth, lies below the terrain it crosses): deepen "
                         "water.river_depth or widen water.river_width");
    const double level = config.water.level;
    std::ostringstream m;
    if (profile.WetArea(level) > 0.0) {
        m << "no terrain below the water level " << Metres(level)
          << " is connected to the terrain's edge (water.fill = \"sea\"): "
          << profile.WetArea(level) / 1e6 << " km^2 lie below it in closed basins. Fill "
          << "them with --set water.fill=all, or raise water.level";
    } else {
        m << "no terrain lies below the water level " << Metres(level) << ": heights are "
          << Metres(profile.lo) << " .. " << Metres(profile.hi) << " (input.height_offset "
          << Metres(config.input.heightOffset) << "). Set water.level within them (--set "
          << "water.level=" << Plain(profile.HeightQuantile(0.1))
          << " floods 10 % of the area) or shift the terrain to the preset's heights (--set "
          << "input.height_offset=" << Plain(level - profile.HeightQuantile(0.1))
          << " puts 10 % of it below " << Metres(level) << ")";
    }
    throw UsageError("water.level", m.str());
}

/// A spacing the user gives, held to the memory (and to sim.max_particles only when set: the
/// backend's default budget is what "auto" aims at, not a cap on deliberate runs).
double CheckGivenSpacing(const SceneConfig& config, const ScenePlanner& planner,
                         const PlanLimits& limits, std::ostringstream& why) {
    PlanLimits budget = limits;
    budget.maxParticles = config.sim.maxParticles;
    const double d = config.sim.spacing;
    const std::string no = WhyNotFits(planner.Plan(d), budget);
    if (!no.empty()) {
        std::ostringstream m;
        m << "the scene at sim.spacing " << Metres(d) << " needs " << no << " ("
          << DescribePlan(planner.Plan(d), limits.backend) << ")";
        if (const auto fit = planner.FinestFitting(budget, d))
            m << ". The finest spacing that fits is " << Metres(*fit)
              << ": --set sim.spacing=" << Plain(*fit)
              << " (or \"auto\"), or crop the input (--srcwin / --projwin)";
        else
            m << ". No spacing up to an eighth of the terrain fits: crop the input";
        throw UsageError("sim.spacing", m.str());
    }
    why << "sim.spacing " << Metres(d) << " (set)";
    return d;
}

/// sim.spacing = "auto": the finest spacing that fits `limits`, at least a third of the input
/// cell, refused when it leaves the water less than 3 particles deep.
double ChooseAutoSpacing(const TerrainProfile& profile, const ScenePlanner& planner,
                         const PlanLimits& limits, std::ostringstream& why) {
    // A third of the input cell (finer adds no terrain detail), unless the water is shallower
    // than a cell: it needs 3 particles through its mean depth whatever the terrain's detail.
    const double depth = planner.MeanWaterDepth(), cellThird = profile.cellSize / 3.0;
    const double finest = std::min(cellThird, depth / 3.0);
    const auto d = planner.FinestFitting(limits, finest);
    if (!d)
        throw UsageError(
            "sim.spacing",
            "no spacing up to an eighth of the terrain fits: " +
                WhyNotFits(planner.Plan(std::max(profile.sizeX, profile.sizeY) / 8), limits) +
                ": crop the input");
    if (*d > depth / 3.0) {
        std::ostringstream m;
        m << "the finest spacing that fits, " << Metres(*d) << " ("
          << DescribePlan(planner.Plan(*d), limits.backend) << "), leaves the water (mean "
          << "depth " << Metres(depth) << " over " << planner.WetArea() / 1e6
          << " km^2) less than 3 particles deep: crop the input (--srcwin / --projwin), "
          << "raise sim.max_particles, or set sim.spacing yourself";
        throw UsageError("sim.spacing", m.str());
    }
    why << "sim.spacing auto = " << Metres(*d) << ": ";
    if (*d == finest && finest == cellThird)
        why << "a third of the input cell (" << Metres(profile.cellSize)
            << "; finer adds no terrain detail)";
    else if (*d == finest)
        why << "a third of the mean water depth (finer than a third of the "
            << Metres(profile.cellSize) << " input cell: the water needs 3 particles)";
    else
        why << "the finest that fits "
            << (limits.maxParticles ? "sim.max_particles = " + Count(double(limits.maxParticles))
                                    : "the memory")
            << " on " << BackendName(limits.backend);
    why << "; the water is " << depth / *d << " particles deep on average";
    return *d;
}

}  // namespace

SpacingChoice ChooseSpacing(const SceneConfig& config, const TerrainProfile& profile,
                            const PlanLimits& limits) {
    const ScenePlanner planner(config, profile);
    RefuseDryTerrain(config, profile, planner);
    if (config.sim.spacing <= 0 && config.sim.soluteSpacing > 0)
        throw UsageError("sim.solute_spacing",
                         "a rock spacing of its own needs an explicit sim.spacing (not auto)");
    SpacingChoice choice;
    std::ostringstream why;
    choice.spacing = config.sim.spacing > 0 ? CheckGivenSpacing(config, planner, limits, why)
                                            : ChooseAutoSpacing(profile, planner, limits, why);
    choice.soluteSpacing = config.sim.soluteSpacing;
    choice.plan = planner.Plan(choice.spacing);
    choice.why = why.str();
    return choice;
}

std::string DescribePlan(const ScenePlan& p, Backend backend) {
    std::ostringstream s;
    s << Count(double(p.counts.fluid)) << " fluid + " << Count(double(p.counts.solute))
      << " erodible rock + " << Count(double(p.counts.shell)) << " rock shell + "
      << Count(double(p.counts.boundary)) << " wall particles, ";
    if (p.counts.reserve > 0) s << Count(double(p.counts.reserve)) << " river reserve, ";
    s << Mib(double(p.counts.bytes)) << " on " << BackendName(backend) << ", "
      << Mib(double(p.hostBytes)) << " host; ";
    s << Count(p.steps) << " steps of " << p.timeStep * 1e3 << " ms";
    return s.str();
}

}  // namespace strata

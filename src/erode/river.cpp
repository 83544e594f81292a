#include "src/erode/river.h"

#include <algorithm>
#include <sstream>
#include <unordered_map>

#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/hydro/hydrology.h"
#include "src/scene/river_corridor.h"

namespace strata {

namespace {

/// More inflows than this are a network, not a river: each costs a cross-section of reserve.
constexpr size_t kMaxRiverSources = 64;

/// The D8 paths of the sources, each a list of raster cells downstream.
struct TracedRiver {
    std::vector<std::vector<uint32_t>> reaches;  ///< cells of each reach, the next cell appended
    std::vector<uint8_t> startsAtSource;         ///< per reach
    size_t sources = 0;
};

/// One traced reach per source of `network` that starts a stretch of its own, each ending on
/// its confluence's cell (so the channel is continuous).
TracedRiver Reaches(const hydro::RiverNetwork& network) {
    TracedRiver t;
    for (const hydro::RiverReach& r : network.reaches) {
        if (r.cells.empty()) continue;
        std::vector<uint32_t> cells = r.cells;
        if (r.joins >= 0) cells.push_back(r.entersAt);
        t.reaches.push_back(std::move(cells));
        t.startsAtSource.push_back(r.cells.front() == r.source);
        ++t.sources;
    }
    return t;
}

void CheckSourceCount(size_t sources, const char* key, const std::string& what) {
    if (sources > kMaxRiverSources)
        throw UsageError(key, std::to_string(sources) + " " + what + ", more than " +
                                  std::to_string(kMaxRiverSources) + " inflows");
}

/// Sources from flow accumulation: the main river's head, or every channel head.
TracedRiver TraceFromArea(const hydro::FlowField& flow, const RiverSettings& river) {
    const hydro::RiverNetwork network = hydro::ChannelNetwork(flow, river.minArea * 1e6);
    if (network.reaches.empty())
        throw UsageError("water.river_min_area",
                         "no channel drains " + FormatNumber(river.minArea, 6) +
                             " km^2 on this raster (its largest drainage area is smaller): "
                             "lower water.river_min_area");
    if (river.source == "main") {
        TracedRiver t;
        t.reaches.push_back(hydro::MainRiver(flow, network));
        t.startsAtSource.push_back(1);
        t.sources = 1;
        return t;
    }
    CheckSourceCount(network.reaches.size(), "water.river_min_area",
                     "channel heads drain " + FormatNumber(river.minArea, 6) +
                         " km^2 (raise water.river_min_area)");
    return Reaches(network);
}

TracedRiver Trace(const hydro::FlowField& flow, const RiverSettings& river) {
    if (river.source == "main" || river.source == "area") return TraceFromArea(flow, river);
    if (river.source != "mask")
        throw UsageError("water.river_source",
                         "expected main, area or mask, got '" + river.source + "'");
    if (river.maskSources.empty())
        throw UsageError("water.river_mask",
                         river.mask.empty() ? "water.river_source = mask needs a raster of sources"
                                            : river.mask + " has no cell > 0: no source");
    CheckSourceCount(river.maskSources.size(), "water.river_mask", "source cells in " + river.mask);
    return Reaches(hydro::TraceRivers(flow, river.maskSources));
}

}  // namespace

std::string ResolveRiver(SceneConfig& config, const Heightfield& terrain) {
    RiverSettings& river = config.water.river;
    if (config.water.fill != "river") return "";
    if (!(river.discharge > 0))
        throw UsageError("water.river_discharge",
                         "water.fill = river needs the discharge at each source (m^3/s, > 0)");
    if (!(river.minArea > 0)) throw UsageError("water.river_min_area", "must be > 0 (km^2)");
    if (!(river.width >= 0)) throw UsageError("water.river_width", "must be >= 0 (0 = auto)");
    if (!(river.depth >= 0)) throw UsageError("water.river_depth", "must be >= 0 (0 = auto)");
    if (!(river.bankWidth >= 0))
        throw UsageError("water.river_bank_width", "must be >= 0 (0 = auto)");
    const hydro::FilledSurface filled = hydro::FillDepressions(terrain);
    const hydro::FlowField flow =
        hydro::MakeFlowField(terrain, hydro::D8FlowDirections(terrain, filled));
    const TracedRiver traced = Trace(flow, river);
    // Sources upstream of every river cell: each source's full D8 path, once per cell.
    std::unordered_map<uint32_t, uint32_t> sourcesAbove;
    for (size_t r = 0; r < traced.reaches.size(); ++r) {
        if (!traced.startsAtSource[r]) continue;
        uint32_t cell = traced.reaches[r].front();
        for (;;) {  // every D8 path ends at an outlet
            ++sourcesAbove[cell];
            const std::optional<size_t> next = flow.Receiver(cell);
            if (!next) break;
            cell = uint32_t(*next);
        }
    }
    river.paths.clear();
    const double offset = config.input.heightOffset;
    auto point = [&](uint32_t cell) {
        const int col = int(cell % uint32_t(terrain.width)),
                  row = int(cell / uint32_t(terrain.width));
        return std::array<double, 3>{col * terrain.cellSizeX,
                                     (terrain.height - 1 - row) * terrain.cellSizeY,
                                     double(filled.z[cell]) + offset};
    };
    double qMax = 0.0;
    size_t cells = 0;
    for (size_t r = 0; r < traced.reaches.size(); ++r) {
        const std::vector<uint32_t>& reach = traced.reaches[r];
        cells += reach.size();
        // Split the reach where tributaries join: one path per run of constant discharge,
        // each ending on the next run's first cell so the channel is continuous.
        size_t start = 0;
        while (start + 1 < reach.size()) {
            const uint32_t k = std::max<uint32_t>(1, sourcesAbove[reach[start]]);
            size_t end = start + 1;
            while (end + 1 < reach.size() && std::max<uint32_t>(1, sourcesAbove[reach[end]]) == k)
                ++end;
            RiverPath p;
            for (size_t c = start; c <= end; ++c) p.points.push_back(point(reach[c]));
            p.discharge = river.discharge * k;
            p.width = river.width > 0 ? river.width : RiverChannelWidth(p.discharge);
            p.depth = river.depth > 0 ? river.depth : RiverChannelDepth(p.discharge);
            p.hasInflow = start == 0 && traced.startsAtSource[r];
            qMax = std::max(qMax, p.discharge);
            river.paths.push_back(std::move(p));
            start = end;
        }
    }
    if (river.paths.empty())
        throw Error(terrain.sourcePath, "the river's D8 path is a single cell: no channel");
    const RiverPath& first = river.paths.front();
    std::ostringstream s;
    s << "river: " << traced.sources << (traced.sources == 1 ? " source" : " sources") << " ("
      << (river.source == "main" ? "the main river's head" : "channel heads")
      << " draining >= " << FormatNumber(river.minArea, 4) << " km^2), " << cells
      << " cells of D8 path, " << FormatNumber(river.discharge, 4)
      << " m^3/s at each source (up to " << FormatNumber(qMax, 4) << "), channel "
      << FormatNumber(first.width, 4) << " m wide and " << FormatNumber(first.depth, 4)
      << " m deep at the first source, bed " << FormatNumber(first.points.front()[2], 5) << " m";
    return s.str();
}

RiverReport MeasureRiverBalance(const HostParticles& final, size_t initialFluid, size_t reserve,
                                double spacing) {
    RiverReport b;
    b.river = true;
    b.particleVolume = spacing * spacing * spacing;
    b.initial = initialFluid;
    size_t waiting = 0;
    for (size_t i = 0; i < final.size(); ++i) {
        const int kind = KindOf(final.pos[i]);
        if (kind == int(ParticleKind::Reserve)) ++waiting;
        if (kind == int(ParticleKind::Drained)) ++b.drained;
        if (kind == int(ParticleKind::Fluid)) ++b.held;
    }
    b.emitted = reserve >= waiting ? reserve - waiting : 0;
    const long long gap =
        (long long)b.initial + (long long)b.emitted - (long long)b.drained - (long long)b.held;
    b.unaccounted = size_t(gap < 0 ? -gap : gap);
    return b;
}

void MeasureErosionAlongPath(RiverReport& report, const ErodedSurface& eroded,
                             const RiverSettings& river, double radius) {
    report.nearPathRadius = radius;
    report.erodedColumns = report.erodedNearPath = 0;
    report.erodedByCells = {};
    const double cell = radius / 3.0;
    for (int j = 0; j < eroded.ny; ++j)
        for (int i = 0; i < eroded.nx; ++i) {
            if (!(eroded.dissolvedThickness[size_t(j) * eroded.nx + i] > 0)) continue;
            ++report.erodedColumns;
            const double x = (i + 0.5) * eroded.spacing, y = (j + 0.5) * eroded.spacing;
            double nearest2 = 1e300;
            for (const RiverPath& path : river.paths)
                for (size_t s = 0; s + 1 < path.points.size(); ++s) {
                    const auto& a = path.points[s];
                    const auto& b = path.points[s + 1];
                    const double ex = b[0] - a[0], ey = b[1] - a[1], len2 = ex * ex + ey * ey;
                    const double t =
                        len2 > 0 ? std::clamp(((x - a[0]) * ex + (y - a[1]) * ey) / len2, 0.0, 1.0)
                                 : 0.0;
                    const double dx = x - a[0] - t * ex, dy = y - a[1] - t * ey;
                    nearest2 = std::min(nearest2, dx * dx + dy * dy);
                }
            report.erodedNearPath += nearest2 <= radius * radius;
            size_t bin = 0;
            while (bin < 3 && nearest2 > (bin + 1) * (bin + 1) * cell * cell) ++bin;
            ++report.erodedByCells[bin];
        }
}

std::string RiverReport::Text() const {
    std::ostringstream s;
    const double v = particleVolume;
    const double in = double(emitted) * v, out = double(drained) * v;
    const double stored = (double(held) - double(initial)) * v;
    s << "river volume: in " << FormatNumber(in, 6) << " m^3 (" << emitted << " particles) = out "
      << FormatNumber(out, 6) << " m^3 (" << drained << ") + stored " << FormatNumber(stored, 6)
      << " m^3 (" << held << " held - " << initial << " at the start); unaccounted " << unaccounted
      << " particles (each " << FormatNumber(v, 6) << " m^3 at rest density)";
    s << "\nriver erosion: " << erodedNearPath << " of " << erodedColumns
      << " eroded lattice columns within " << FormatNumber(nearPathRadius, 4)
      << " m (3 input cells) of the D8 path";
    if (erodedColumns > 0)
        s << " (" << FormatNumber(100.0 * double(erodedNearPath) / double(erodedColumns), 4)
          << " %); within 1, 2, 3 cells and beyond: " << erodedByCells[0] << ", "
          << erodedByCells[1] << ", " << erodedByCells[2] << ", " << erodedByCells[3];
    return s.str();
}

}  // namespace strata

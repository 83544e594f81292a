// water.fill = "river": the river's sources and D8 paths on the input raster, resolved into
// the local-metre paths the scene builder and planner lay the channel along.
#pragma once

#include <array>
#include <string>

#include "cuda/particles.h"
#include "src/export/eroded_surface.h"
#include "src/scene/scene_config.h"
#include "src/terrain/heightfield.h"

namespace strata {

/// For water.fill = "river": fills the input's depressions (Priority-Flood), routes it by D8,
/// finds the sources (water.river_source: the main river's head, or every channel head whose
/// drainage area reaches water.river_min_area) and sets water.river.paths: one path per
/// stretch of constant discharge (k sources upstream carry k times water.river_discharge),
/// each with its channel's width and depth (given, or by hydraulic geometry from its
/// discharge) and the bed heights of the filled surface. Returns what it found, for the run's
/// messages; "" for the other fills. Throws UsageError naming the key at fault.
std::string ResolveRiver(SceneConfig& config, const Heightfield& terrain);

/// A river run's report: the water volume balance, by particle counts of the fluid spacing d
/// (each particle d^3 of water at rest density): in = out + the change of the water held; and
/// how closely the erosion follows the river's D8 path.
struct RiverReport {
    bool river = false;           ///< water.fill = river (else nothing to report)
    double particleVolume = 0.0;  ///< d^3 (m^3)
    size_t initial = 0;           ///< fluid particles at the start
    size_t emitted = 0;           ///< reserve that the inflows emitted
    size_t drained = 0;           ///< fluid that left through the open outflow
    size_t held = 0;              ///< fluid particles at the end
    size_t unaccounted = 0;       ///< initial + emitted - drained - held, in magnitude (0 expected)
    size_t erodedColumns = 0;     ///< rock lattice columns where rock dissolved
    size_t erodedNearPath = 0;    ///< of them, within nearPathRadius of a D8 path
    double nearPathRadius = 0.0;  ///< m: 3 input cells (the issue's target: >= 90 % within)
    /// Eroded columns by distance from the path: within 1, 2, 3 thirds of nearPathRadius (input
    /// cells), and beyond: where the erosion off the path lies.
    std::array<size_t, 4> erodedByCells{};
    std::string Text() const;  ///< two lines for the run summary
};

/// The balance of `final` (the simulation's end state) against the scene's counts at the start
/// (`initialFluid` fluid, `reserve` reserve particles) at fluid spacing `spacing`.
RiverReport MeasureRiverBalance(const HostParticles& final, size_t initialFluid, size_t reserve,
                                double spacing);

/// Fills report.erodedColumns, erodedNearPath and erodedByCells: the columns of `eroded` with
/// dissolved rock, those whose centre lies within `radius` m of a path of `river`, and all of
/// them by distance in thirds of `radius`.
void MeasureErosionAlongPath(RiverReport& report, const ErodedSurface& eroded,
                             const RiverSettings& river, double radius);

}  // namespace strata

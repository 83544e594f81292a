// `hard-utm`: the same headland georeferenced at the origin and at UTM-sized coordinates
// (500 km E, 5000 km N). strata simulates in the grid's local frame, so the particles, the
// dissolved rock and the eroded heightmap must be identical bit for bit; in float32, absolute
// coordinates there would be quantised to 0.5 m, coarser than the particle spacing.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "src/export/eroded_surface.h"
#include "src/scene/scene_builder.h"
#include "src/scene/terrain_generators.h"
#include "src/validation/hard_cases.h"
#include "src/validation/validation_scenes.h"

namespace strata {

namespace {
constexpr double kEasting = 500000.0, kNorthing = 5000000.0;  ///< m, the UTM false easting
constexpr double kDuration = 2.0;                             ///< s
/// m: the third run's terrain, water and beds are raised by this.
constexpr double kRaise = 1000.0;

struct UtmRun {
    RunRecord run;
    SceneEstimate counts;
    HostParticles initial;
    std::vector<double> dissolved;  ///< m^3 per layer
    Heightfield eroded;
};

UtmRun Erode(const std::string& label, const SceneConfig& c, const Heightfield& hf,
             Backend backend) {
    UtmRun u;
    const BuiltScene scene = BuildScene(c, hf, backend);
    u.counts = scene.counts;
    u.initial = scene.particles;
    MonitorOptions m;
    m.sampleInterval = 0.1;
    m.zRef = float(c.water.level);
    u.run = RunMonitored(label, scene.sim, scene.particles, kDuration, m);
    const ErodedSurface e = ComputeErodedSurface(scene, u.run.last);
    for (const LayerTally& l : e.layers) u.dissolved.push_back(l.dissolvedVolume);
    u.eroded = ErodedHeightfield(hf, e);
    return u;
}

bool SamePositions(const HostParticles& a, const HostParticles& b) {
    return a.size() == b.size() &&
           std::memcmp(a.pos.data(), b.pos.data(), a.pos.size() * sizeof(Vec4)) == 0;
}

/// The headland under coastal-arch's waves (scenes/hard-utm.toml), `res` particles across its
/// neck.
SceneConfig UtmConfig(int res, float cfl) {
    SceneConfig c = LoadValidationScene("hard-utm");
    c.sim.spacing = c.terrain.neck / res;
    if (cfl > 0.0f) c.sim.cfl = cfl;
    return c;
}

/// The local heightfield georeferenced at UTM-sized coordinates (kEasting, kNorthing).
Heightfield AtUtm(const Heightfield& local) {
    Heightfield utm = local;
    utm.geo.hasGeotransform = true;
    utm.geo.geotransform = {kEasting - 0.5 * local.cellSizeX,
                            local.cellSizeX,
                            0.0,
                            kNorthing + (local.height - 0.5) * local.cellSizeY,
                            0.0,
                            -local.cellSizeY};
    return utm;
}

/// Heights stay absolute: the same terrain 1000 m up (water and beds with it) rounds its
/// particle heights to float32 steps of 6e-5 m instead of 4e-7 m. Reported, not required.
UtmRun ErodeRaised(const SceneConfig& c, const Heightfield& utm, Backend backend) {
    Heightfield raised = utm;
    for (float& z : raised.z) z = float(z + kRaise);
    SceneConfig cr = c;
    cr.water.level += kRaise;
    for (LayerSpec& l : cr.layers) l.topElevation += kRaise;
    return Erode("same, 1000 m up", cr, raised, backend);
}

/// The origin's run (a) against the UTM run (b) and the raised one (r).
struct UtmComparison {
    bool sameCounts = false, sameBits = false;
    double maxHeightDiff = 0.0, maxVolumeDiff = 0.0, dissolvedTotal = 0.0;
    size_t lowered = 0;  ///< cells of the origin's run lowered by the erosion
    double raisedHeightDiff = 0.0, raisedVolume = 0.0;
};

UtmComparison Compare(const UtmRun& a, const UtmRun& b, const UtmRun& r, const Heightfield& local) {
    UtmComparison k;
    k.sameCounts = a.counts.fluid == b.counts.fluid && a.counts.solute == b.counts.solute &&
                   a.counts.shell == b.counts.shell && a.counts.boundary == b.counts.boundary;
    for (size_t i = 0; i < a.dissolved.size(); ++i) {
        k.maxVolumeDiff = std::max(k.maxVolumeDiff, std::fabs(a.dissolved[i] - b.dissolved[i]));
        k.dissolvedTotal += a.dissolved[i];
    }
    for (size_t i = 0; i < a.eroded.z.size(); ++i)
        k.maxHeightDiff =
            std::max(k.maxHeightDiff, double(std::fabs(a.eroded.z[i] - b.eroded.z[i])));
    k.sameBits =
        std::memcmp(a.eroded.z.data(), b.eroded.z.data(), a.eroded.z.size() * sizeof(float)) == 0;
    for (size_t i = 0; i < a.eroded.z.size(); ++i) k.lowered += a.eroded.z[i] != local.z[i];
    for (size_t i = 0; i < a.eroded.z.size(); ++i)
        k.raisedHeightDiff = std::max(
            k.raisedHeightDiff, std::fabs(double(r.eroded.z[i]) - kRaise - double(a.eroded.z[i])));
    for (double v : r.dissolved) k.raisedVolume += v;
    return k;
}

std::string UtmHeader(const SceneConfig& c, const UtmRun& a, Backend backend) {
    // What float32 absolute coordinates would cost there: the gap between adjacent floats.
    const double ulpNorth = double(std::nextafter(float(kNorthing), 1e30f)) - kNorthing;
    std::ostringstream t;
    t << "hard-utm: headland " << c.terrain.sizeX << " x " << c.terrain.sizeY << " m, "
      << DescribeParticleCounts(a.counts) << ", spacing " << c.sim.spacing
      << " m, coastal-arch waves for " << kDuration << " s, device " << DeviceDescription(backend)
      << "\n";
    t << "  a float32 coordinate at " << kNorthing / 1000 << " km N is quantised to " << ulpNorth
      << " m (spacing " << c.sim.spacing << " m): only a local frame can hold the particles\n";
    return t.str();
}

void JudgeUtm(HardCaseReport& rep, const UtmRun& a, const UtmRun& b, const UtmComparison& k,
              const Heightfield& utm) {
    rep.Check("particle counts differ", !k.sameCounts, "0 (identical)", k.sameCounts);
    rep.Check("initial positions differ", !SamePositions(a.initial, b.initial),
              "0 (identical bits)", SamePositions(a.initial, b.initial));
    rep.Check("both finished clean", a.run.Clean() && b.run.Clean(), "1",
              a.run.Clean() && b.run.Clean());
    rep.Check("rock dissolved", k.dissolvedTotal, "> 0 m^3 (the comparison is not empty)",
              k.dissolvedTotal > 0.0);
    rep.Check("dissolved volume difference, worst layer", k.maxVolumeDiff, "<= 1e-9 m^3",
              k.maxVolumeDiff <= 1e-9);
    rep.Check("eroded height difference", k.maxHeightDiff, "<= 1e-6 m", k.maxHeightDiff <= 1e-6);
    const bool geoKept =
        b.eroded.geo.geotransform == utm.geo.geotransform && b.eroded.geo.hasGeotransform;
    rep.Check("georeferencing carried to the eroded heightmap", geoKept, "1", geoKept);
}

std::string UtmNotes(const SceneConfig& c, const UtmRun& a, const UtmRun& r, const UtmComparison& k,
                     const Heightfield& local) {
    std::ostringstream n;
    n << "  eroded heightmaps bit-identical: " << (k.sameBits ? "yes" : "no") << "; " << k.lowered
      << " of " << local.CellCount() << " cells lowered; dissolved (m^3):";
    for (size_t i = 0; i < a.dissolved.size(); ++i)
        n << " " << c.layers[i].name << " " << a.dissolved[i] << ";";
    n << "\n";
    n << "  1000 m up: " << r.counts.fluid << " fluid + " << r.counts.solute << " erodible rock ("
      << (r.counts.fluid == a.counts.fluid && r.counts.solute == a.counts.solute ? "same"
                                                                                 : "different")
      << " counts), " << k.raisedVolume << " m^3 dissolved (vs " << k.dissolvedTotal
      << "), eroded heights differ by up to " << k.raisedHeightDiff << " m\n";
    return n.str();
}
}  // namespace

HardCaseReport MeasureHardUtm(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 8;
    SceneConfig c = UtmConfig(res, options.cfl);
    const Heightfield local = GenerateTerrain(c.terrain, c.seed);
    const Heightfield utm = AtUtm(local);
    c.terrain.kind.clear();  // the scene is built from the heightfields given

    const UtmRun a = Erode("local origin", c, local, options.backend);
    const UtmRun b = Erode("500 km E, 5000 km N", c, utm, options.backend);
    const UtmRun r = ErodeRaised(c, utm, options.backend);
    const UtmComparison k = Compare(a, b, r, local);

    HardCaseReport rep;
    rep.name = "hard-utm";
    rep.runs = {a.run, b.run, r.run};
    rep.header = UtmHeader(c, a, options.backend);
    JudgeUtm(rep, a, b, k, utm);
    rep.notes = UtmNotes(c, a, r, k, local);
    return rep;
}

}  // namespace strata

// `hard-terrain`: heightfields real DEMs hand strata. Nodata holes (masked, reported, never
// sampled), a single-cell spike 20 m up and a single-cell pit 5 m down (DEM artefacts), and
// perfectly flat ground each build a scene and run a second of waves without NaN or blow-up;
// flat ground above the water and a heightfield that is all nodata are impossible scenes and
// must be refused with a clear strata::Error.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <sstream>

#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/export/eroded_surface.h"
#include "src/scene/scene_builder.h"
#include "src/validation/hard_cases.h"
#include "src/validation/validation_scenes.h"

namespace strata {

namespace {
constexpr int kCols = 41, kRows = 21;  ///< 4 x 2 m at 0.1 m cells
constexpr double kCell = 0.1;
constexpr double kDuration = 1.0;  ///< s

/// A sea bed at 0.5 m running up a beach to 2 m at the far end.
double Beach(double x, double) { return x < 2.5 ? 0.5 : 0.5 + (x - 2.5); }

int Col(double x) { return int(std::lround(x / kCell)); }
int Row(double y) { return kRows - 1 - int(std::lround(y / kCell)); }

/// The beach's water, waves and beds (scenes/hard-terrain.toml) at 1 m / res.
SceneConfig Config(int res, float cfl) {
    SceneConfig c = LoadValidationScene("hard-terrain");
    c.sim.spacing = 1.0 / res;
    if (cfl > 0.0f) c.sim.cfl = cfl;
    return c;
}

/// What one terrain gave: the build (or its refusal) and the run.
struct TerrainCase {
    std::string label;
    bool built = false;
    std::string refusal;  ///< the strata::Error of an impossible scene
    SceneEstimate counts;
    size_t maskedInput = 0, maskedColumns = 0, particlesInMasked = 0, fluidInMaskedAtEnd = 0;
    bool nodataKept = true;  ///< the eroded heightmap keeps every nodata cell's bits and mask
    double speedBound = 0.0, hammer = 0.0;
    RunRecord run;
};

TerrainCase RunTerrain(const std::string& label, const SceneConfig& c, const Heightfield& hf,
                       Backend backend) {
    TerrainCase t;
    t.label = label;
    for (uint8_t v : hf.valid) t.maskedInput += v == 0;
    BuiltScene scene;
    try {
        scene = BuildScene(c, hf, backend);
    } catch (const Error& e) {
        t.refusal = e.what();
        return t;
    }
    t.built = true;
    t.counts = scene.counts;
    const RockLattice& L = scene.lattice;
    auto masked = [&](Vec4 x) {
        const int i = std::clamp(int(x.x / L.spacing), 0, L.nx - 1);
        const int j = std::clamp(int(x.y / L.spacing), 0, L.ny - 1);
        // Inside the closure (water above it, over the hole, is where it should be).
        return L.closed[L.Column(i, j)] != 0 && x.z < L.surface[L.Column(i, j)];
    };
    for (uint8_t closed : L.closed) t.maskedColumns += closed;
    // A closed column holds only rock that never dissolves (E0 = FLT_MAX) and no water.
    for (size_t i = 0; i < scene.particles.size(); ++i) {
        const Vec4 x = scene.particles.pos[i];
        const bool erodibleOrWater =
            KindOf(x) == int(ParticleKind::Fluid) ||
            (KindOf(x) == int(ParticleKind::Solute) && scene.particles.activation[i] < FLT_MAX);
        t.particlesInMasked += erodibleOrWater && masked(x);
    }
    MonitorOptions m;
    m.sampleInterval = 0.02;
    m.zRef = float(L.zLow);
    t.run = RunMonitored(label, scene.sim, scene.particles, kDuration, m);
    for (const Vec4& x : t.run.last.pos)
        t.fluidInMaskedAtEnd += KindOf(x) == int(ParticleKind::Fluid) && masked(x);
    // A parcel falls at most from the ceiling to the lattice floor, and the waves add at most
    // A T / pi in a half period.
    t.speedBound = std::sqrt(2.0 * 9.81 * (c.water.level + c.water.splashHeight - L.zLow)) +
                   c.forces.waveAmplitude * c.forces.wavePeriod / M_PI;
    t.hammer = WaterHammerCompression(scene.sim.sph, t.run.maxSpeed);
    const Heightfield eroded = ErodedHeightfield(hf, ComputeErodedSurface(scene, t.run.last));
    for (size_t i = 0; i < hf.CellCount(); ++i)
        if (!hf.valid[i])
            t.nodataKept = t.nodataKept && !eroded.valid[i] &&
                           std::memcmp(&eroded.z[i], &hf.z[i], sizeof(float)) == 0;
    return t;
}

void Invalidate(Heightfield& hf, int col, int row) {
    hf.valid[hf.Index(col, row)] = 0;
    hf.z[hf.Index(col, row)] = -9999.0f;  // the raster's nodata value, as a reader leaves it
    hf.masked.nodata += 1;
}

/// The beach with nodata holes: a 4 x 4-cell hole under the water, one cell on the beach and
/// a strip along the far edge.
Heightfield BeachWithHoles() {
    Heightfield holes = MakeHeightfield(kCols, kRows, kCell, Beach);
    holes.nodata = -9999.0;
    for (int col = Col(1.0); col < Col(1.4); ++col)  // a 4 x 4-cell hole under the water
        for (int row = Row(1.1); row < Row(0.7); ++row) Invalidate(holes, col, row);
    Invalidate(holes, Col(3.0), Row(0.5));  // one cell on the beach
    for (int row = 0; row < kRows; ++row) Invalidate(holes, kCols - 1, row);  // an edge strip
    return holes;
}

/// The beach with one cell under the water at height z (a spike or a pit).
Heightfield BeachWithCellAt(float z) {
    Heightfield hf = MakeHeightfield(kCols, kRows, kCell, Beach);
    hf.z[hf.Index(Col(1.5), Row(1.0))] = z;
    return hf;
}

/// Every terrain, in the order of the table: holes, spike, pit, flat, flat above water, all
/// nodata (the checks name them by this index).
std::vector<TerrainCase> RunTerrains(const SceneConfig& c, Backend backend) {
    std::vector<TerrainCase> cases;
    cases.push_back(RunTerrain("nodata holes", c, BeachWithHoles(), backend));
    cases.push_back(RunTerrain("spike 20 m up", c, BeachWithCellAt(20.0f), backend));
    cases.push_back(RunTerrain("pit 5 m down", c, BeachWithCellAt(-5.0f), backend));

    const Heightfield flat =
        MakeHeightfield(kCols, kRows, kCell, [](double, double) { return 0.8; });
    cases.push_back(RunTerrain("flat", c, flat, backend));

    const Heightfield dry =
        MakeHeightfield(kCols, kRows, kCell, [](double, double) { return 1.5; });
    cases.push_back(RunTerrain("flat above water", c, dry, backend));

    Heightfield none = MakeHeightfield(kCols, kRows, kCell, Beach);
    for (int row = 0; row < kRows; ++row)
        for (int col = 0; col < kCols; ++col) Invalidate(none, col, row);
    cases.push_back(RunTerrain("all nodata", c, none, backend));
    return cases;
}

std::string TerrainHeader(const SceneConfig& c, const std::vector<TerrainCase>& cases,
                          Backend backend) {
    std::ostringstream t;
    t << "hard-terrain: 4 x 2 m beach, " << kCell << " m cells, spacing " << c.sim.spacing
      << " m, waves " << c.forces.waveAmplitude << " m/s^2 every " << c.forces.wavePeriod
      << " s for " << kDuration << " s, device " << DeviceDescription(backend) << "\n";
    t << "  terrain            fluid  rock   walls  nodata_cells  masked_columns  refused\n";
    for (const TerrainCase& k : cases) {
        std::string name = k.label;
        name.resize(17, ' ');
        t << "  " << name << "  " << k.counts.fluid << "  " << k.counts.solute + k.counts.shell
          << "  " << k.counts.boundary << "  " << k.maskedInput << "  " << k.maskedColumns << "  "
          << (k.built ? "-" : k.refusal) << "\n";
    }
    return t.str();
}

/// What every built terrain's run must do.
void JudgeRuns(HardCaseReport& rep, const std::vector<TerrainCase>& cases) {
    for (const TerrainCase& k : cases) {
        if (!k.built) continue;
        rep.CheckClean(k.run, k.label + ": finished clean");
        rep.Check(k.label + ": max speed", k.run.maxSpeed,
                  "<= sqrt(2 g H) + A T / pi = " + FormatNumber(k.speedBound, 3) + " m/s",
                  k.run.maxSpeed <= k.speedBound);
        rep.Check(k.label + ": mean compression", k.run.worstMeanCompression, "<= 0.01",
                  k.run.worstMeanCompression <= 0.01);
        rep.Check(k.label + ": worst particle compression", k.run.worstCompression,
                  "<= water hammer at vmax = " + FormatNumber(k.hammer, 3),
                  k.run.worstCompression <= k.hammer);
    }
}

/// The nodata holes (cases[0]) and the two impossible scenes (cases[4], cases[5]).
void JudgeSpecialCases(HardCaseReport& rep, const std::vector<TerrainCase>& cases) {
    const TerrainCase& h = cases[0];
    rep.Check("nodata: masked lattice columns", double(h.maskedColumns),
              "> 0, with " + std::to_string(h.maskedInput) + " nodata cells reported",
              h.maskedColumns > 0);
    rep.Check("nodata: erodible rock or water sampled in a closed column",
              double(h.particlesInMasked), "0", h.particlesInMasked == 0);
    rep.Check("nodata: cells kept bit for bit in the eroded heightmap", h.nodataKept, "1",
              h.nodataKept);
    // A nodata column is closed with non-erodible rock up to its neighbours' mean height: were
    // it open, it would be a shaft down to the lattice floor the water pours into (10 % of the
    // water at CI size, landing at ~5 m/s, before the closure was added).
    const double poured = double(h.fluidInMaskedAtEnd) / std::max<double>(h.counts.fluid, 1.0);
    rep.Check("nodata: fraction of the water inside closed columns at the end", poured, "0",
              h.fluidInMaskedAtEnd == 0);
    const TerrainCase& d = cases[4];
    const bool dryRefused = !d.built && d.refusal.find("water.level") != std::string::npos;
    rep.Check("flat above water refused naming water.level", dryRefused, "1", dryRefused);
    const TerrainCase& z = cases[5];
    const bool noneRefused = !z.built && z.refusal.find("no valid heights") != std::string::npos;
    rep.Check("all nodata refused", noneRefused, "1", noneRefused);
}

std::string TerrainNotes(const std::vector<TerrainCase>& cases) {
    const TerrainCase& h = cases[0];
    std::ostringstream n;
    n << "  nodata columns are closed with non-erodible rock; " << h.fluidInMaskedAtEnd << " of "
      << h.counts.fluid << " fluid particles are in them after " << kDuration << " s\n";
    n << "  the pit deepens the lattice: " << cases[2].counts.boundary << " wall particles vs "
      << cases[1].counts.boundary << " with the spike instead\n";
    return n.str();
}
}  // namespace

HardCaseReport MeasureHardTerrain(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 12;
    const SceneConfig c = Config(res, options.cfl);
    const std::vector<TerrainCase> cases = RunTerrains(c, options.backend);

    HardCaseReport rep;
    rep.name = "hard-terrain";
    rep.header = TerrainHeader(c, cases, options.backend);
    for (const TerrainCase& k : cases)
        if (k.built) rep.runs.push_back(k.run);
    JudgeRuns(rep, cases);
    JudgeSpecialCases(rep, cases);
    rep.notes = TerrainNotes(cases);
    return rep;
}

}  // namespace strata

// `hard-strata`: degenerate strata under still water. A bed thinner than the particle spacing
// (must be reported, not crash), a bed of activation energy 0 (under the `surface` model it
// recedes at the full rate Z wherever water touches it, still or not: exp(-0 / e) = 1; only
// wetted particles may go) and one of infinite activation energy (never dissolves, however long
// the water works on it). Both behaviours are checked particle by particle.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <sstream>

#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/scene/scene_builder.h"
#include "src/validation/hard_cases.h"

namespace strata {

namespace {
enum Layer { kInstant = 0, kThin = 1, kAdamant = 2, kBedrock = 3 };

/// Fluid positions binned in cells of the support radius, to find the rock that water touches.
class FluidCells {
  public:
    FluidCells(const HostParticles& snap, float h) : h_(h) {
        lo_ = {1e30f, 1e30f, 1e30f};
        Vec3 hi{-1e30f, -1e30f, -1e30f};
        for (size_t i = 0; i < snap.size(); ++i) {
            if (KindOf(snap.pos[i]) != int(ParticleKind::Fluid)) continue;
            const Vec3 x = Xyz(snap.pos[i]);
            lo_ = {std::min(lo_.x, x.x), std::min(lo_.y, x.y), std::min(lo_.z, x.z)};
            hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
            fluid_.push_back(x);
        }
        n_[0] = int((hi.x - lo_.x) / h) + 1;
        n_[1] = int((hi.y - lo_.y) / h) + 1;
        n_[2] = int((hi.z - lo_.z) / h) + 1;
        cells_.assign(fluid_.empty() ? 0 : size_t(n_[0]) * n_[1] * n_[2], {});
        for (size_t f = 0; f < fluid_.size(); ++f) cells_[Cell(fluid_[f])].push_back(f);
    }
    /// 1: a fluid particle lies within the support radius (r^2 < h^2, as the core tests it);
    /// 0: none; -1: the nearest is within float round-off of h (not counted either way).
    int Touches(Vec3 x) const {
        if (fluid_.empty()) return 0;
        const float h2 = h_ * h_;
        int result = 0;
        const int ci = int(std::floor((x.x - lo_.x) / h_)),
                  cj = int(std::floor((x.y - lo_.y) / h_));
        const int ck = int(std::floor((x.z - lo_.z) / h_));
        for (int k = ck - 1; k <= ck + 1; ++k)
            for (int j = cj - 1; j <= cj + 1; ++j)
                for (int i = ci - 1; i <= ci + 1; ++i) {
                    if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
                    for (size_t f : cells_[(size_t(k) * n_[1] + j) * n_[0] + i]) {
                        const float r2 = Norm2(x - fluid_[f]);
                        if (std::fabs(r2 - h2) <= 1e-5f * h2) {
                            result = -1;
                        } else if (r2 < h2 && r2 > 0.0f) {
                            return 1;
                        }
                    }
                }
        return result;
    }

  private:
    size_t Cell(Vec3 x) const {
        const int i = std::min(int((x.x - lo_.x) / h_), n_[0] - 1);
        const int j = std::min(int((x.y - lo_.y) / h_), n_[1] - 1);
        const int k = std::min(int((x.z - lo_.z) / h_), n_[2] - 1);
        return (size_t(k) * n_[1] + j) * n_[0] + i;
    }
    float h_;
    Vec3 lo_{};
    int n_[3] = {0, 0, 0};
    std::vector<Vec3> fluid_;
    std::vector<std::vector<size_t>> cells_;
};
}  // namespace

HardCaseReport MeasureHardStrata(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 20;
    const double d = 1.0 / res;  // particles per metre
    const double surface = 1.0, thinThickness = 0.4 * d;
    SceneConfig c;
    c.name = "hard-strata";
    c.water.level = surface + 0.5;
    c.water.splashHeight = 0.2;
    c.sim.spacing = d;
    c.sim.erosionDepth = 0.3;
    SetHardCaseSimSettings(c.sim);
    // The instant bed goes in a few steps: the 0.5 m column drops into a void up to 0.2 m deep
    // (2 m/s) and its landing throws jets at about 2.5x that (hard-impact measures the ratio).
    // With max_speed = 2 (the fall alone) the flow reaches Mach 0.3 and 23 % compression.
    c.sim.maxSpeed = 5.0;
    if (options.cfl > 0.0f) c.sim.cfl = options.cfl;
    LayerSpec instant, thin, adamant, bedrock;
    instant.name = "instant";
    instant.activationEnergy = 0.0;
    thin.name = "thin";
    thin.activationEnergy = 0.05;
    // A 3 degree dip: the thin bed crosses the rock lattice's rows, sampled where it holds a
    // voxel centre and missing where it falls between two.
    thin.topKind = LayerTopKind::Elevation;
    thin.topElevation = surface - 0.1;
    thin.dipDegrees = 3.0;
    thin.dipDirectionDegrees = 90.0;
    thin.thickness = thinThickness;
    adamant.name = "adamant";
    adamant.activationEnergy = std::numeric_limits<double>::infinity();
    bedrock.name = "bedrock";
    bedrock.erodible = false;
    bedrock.topKind = LayerTopKind::Elevation;
    bedrock.topElevation = surface - 0.4;
    c.layers = {instant, thin, adamant, bedrock};

    HardCaseReport rep;
    rep.name = "hard-strata";
    // E0 = 0 through the strata model: refused (it wants a positive energy) with the key named.
    std::string refusal;
    try {
        StrataModel model(c.layers, 1);
    } catch (const Error& e) {
        refusal = e.what();
    }
    // The core takes E0 = 0 as given: the scene is sampled with a placeholder and the instant
    // bed's erodible particles get E0 = 0 before the run.
    c.layers[kInstant].activationEnergy = 1.0;
    const Heightfield hf = MakeHeightfield(31, 21, 0.05, [&](double, double) { return surface; });
    BuiltScene scene = BuildScene(c, hf, options.backend);
    size_t perLayer[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < scene.particles.size(); ++i) {
        if (KindOf(scene.particles.pos[i]) != int(ParticleKind::Solute)) continue;
        const int layer = scene.particles.layer[i];
        if (layer == kInstant && scene.particles.activation[i] != FLT_MAX)
            scene.particles.activation[i] = 0.0f;
        if (layer >= 0 && layer < 4) ++perLayer[layer];
    }
    const bool thinReported = std::find(scene.thinLayers.begin(), scene.thinLayers.end(), "thin") !=
                              scene.thinLayers.end();

    // Step by step: the instant bed's particles a fluid particle touches in one snapshot are
    // exactly those that dissolve in the next step (the core dissolves with the positions the
    // step starts from, i.e. the previous snapshot's).
    const float h = scene.sim.sph.supportRadius;
    std::vector<int> touchedBefore;  // per particle: FluidCells::Touches at the last snapshot
    std::vector<int> kindBefore;
    long dissolvedUntouched = 0, instantDissolved = 0, borderline = 0;
    long instantTouchedSteps = 0;
    MonitorOptions m;
    m.sampleSteps = 1;
    m.zRef = float(surface);
    m.onSample = [&](const Simulation&, const HostParticles& snap, const FluidStats&) {
        const FluidCells cells(snap, h);
        std::vector<int> touched(snap.size(), 0), kind(snap.size(), 0);
        bool any = false;
        for (size_t i = 0; i < snap.size(); ++i) {
            kind[i] = KindOf(snap.pos[i]);
            if (snap.layer[i] != kInstant || snap.activation[i] != 0.0f) continue;
            if (kind[i] == int(ParticleKind::Solute)) {
                touched[i] = cells.Touches(Xyz(snap.pos[i]));
                any = any || touched[i] == 1;
            }
            if (kindBefore.empty() || kindBefore[i] != int(ParticleKind::Solute)) continue;
            const bool gone = kind[i] == int(ParticleKind::Dissolved);
            instantDissolved += gone;
            if (touchedBefore[i] == -1) {
                ++borderline;
            } else if (touchedBefore[i] == 0 && gone) {
                ++dissolvedUntouched;
            }
        }
        instantTouchedSteps += any;
        touchedBefore = std::move(touched);
        kindBefore = std::move(kind);
    };
    const double duration = 1.0;
    rep.runs.push_back(RunMonitored("still water", scene.sim, scene.particles, duration, m));
    const RunRecord& run = rep.runs.back();

    // The infinitely hard bed: none dissolved, though the water reached it.
    size_t adamantDissolved = 0, adamantWetted = 0, adamantErodible = 0, instantLeft = 0;
    float adamantProgress = 0.0f;
    const FluidCells lastCells(run.last, h);
    for (size_t i = 0; i < run.last.size(); ++i) {
        const int layer = run.last.layer[i];
        if (layer == kAdamant && run.last.activation[i] != FLT_MAX) {
            ++adamantErodible;
            adamantDissolved += run.last.dissolvedAt[i] >= 0.0f;
            adamantWetted += lastCells.Touches(Xyz(run.last.pos[i])) == 1;
            adamantProgress = std::max(adamantProgress, run.last.energy[i]);
        }
        if (layer == kInstant && run.last.activation[i] == 0.0f)
            instantLeft += KindOf(run.last.pos[i]) == int(ParticleKind::Solute);
    }

    std::ostringstream t;
    t << "hard-strata: " << scene.counts.fluid << " fluid + " << scene.counts.solute
      << " erodible rock + " << scene.counts.shell << " rock shell + " << scene.counts.boundary
      << " wall particles, spacing " << d << " m, 0.5 m of still water over four beds, " << duration
      << " s, device " << DeviceDescription(options.backend) << "\n";
    t << "  bed       E0_m2/s2  thickness_m      rock_particles\n";
    t << "  instant   0         0.10-0.18        " << perLayer[kInstant] << "\n";
    t << "  thin      0.05      " << thinThickness << " (0.4 d)  " << perLayer[kThin]
      << (thinReported ? "  reported thinner than the spacing" : "  NOT reported") << "\n";
    t << "  adamant   inf       to the bedrock   " << perLayer[kAdamant] << "\n";
    t << "  bedrock   -         -                " << perLayer[kBedrock] << "\n";
    rep.header = t.str();
    rep.Check("thin bed reported", thinReported, "1 (in the scene's thin-layer warnings)",
              thinReported);
    const bool named = refusal.find("activation_energy") != std::string::npos;
    rep.Check("E0 = 0 in the strata model refused naming the key", named,
              "1 (a clear error, not a silent run)", named);
    rep.Check("finished clean", run.Clean(), "1 (no error, no NaN, nothing lost)", run.Clean());
    rep.Check("E0 = 0: dissolved in still water", double(instantDissolved), "> 0 particles",
              instantDissolved > 0);
    rep.Check("E0 = 0: dissolved without contact", double(dissolvedUntouched), "0 particles",
              dissolvedUntouched == 0);
    rep.Check("E0 = inf: dissolved", double(adamantDissolved), "0, with the bed wetted",
              adamantDissolved == 0 && adamantWetted > 0);
    rep.Check("mean compression", run.worstMeanCompression, "<= 0.01 (WCSPH, M^2 at c0 = 10 v)",
              run.worstMeanCompression <= 0.01);
    // The column landing on the hard bed is an impact: its worst particle is bounded by the
    // water hammer of the fastest flow.
    const double hammer = WaterHammerCompression(scene.sim.sph, run.maxSpeed);
    rep.Check("worst particle compression", run.worstCompression,
              "<= water hammer at vmax = " + FormatNumber(hammer, 3),
              run.worstCompression <= hammer);
    std::ostringstream n;
    n << "  strata model on E0 = 0: " << (refusal.empty() ? "accepted" : refusal) << "\n";
    n << "  E0 = 0: " << instantDissolved << " of " << perLayer[kInstant] << " dissolved, "
      << instantLeft << " left (never reached), in contact during " << instantTouchedSteps << " of "
      << run.steps << " steps; " << borderline << " contacts within round-off of h not judged\n";
    n << "  E0 = inf: " << adamantWetted << " of " << adamantErodible
      << " particles (the shell below excluded) wetted at the end (largest dissolved fraction "
      << adamantProgress << "), none may dissolve\n";
    rep.notes = n.str();
    return rep;
}

}  // namespace strata

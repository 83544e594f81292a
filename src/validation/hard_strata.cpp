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

constexpr double kSurface = 1.0;   ///< m: the rock's flat top
constexpr double kDuration = 1.0;  ///< s of still water

/// The thin bed's thickness: 0.4 fluid spacings d.
double ThinThickness(double d) { return 0.4 * d; }

/// 0.5 m of still water over the four beds (instant, thin, adamant, bedrock) at spacing d.
SceneConfig StrataConfig(double d, float cfl) {
    SceneConfig c;
    c.name = "hard-strata";
    c.water.level = kSurface + 0.5;
    c.water.splashHeight = 0.2;
    c.sim.spacing = d;
    c.sim.erosionDepth = 0.3;
    SetHardCaseSimSettings(c.sim);
    // The instant bed goes in a few steps: the 0.5 m column drops into a void up to 0.2 m deep
    // (2 m/s) and its landing throws jets at about 2.5x that (hard-impact measures the ratio).
    // With max_speed = 2 (the fall alone) the flow reaches Mach 0.3 and 23 % compression.
    c.sim.maxSpeed = 5.0;
    if (cfl > 0.0f) c.sim.cfl = cfl;
    LayerSpec instant, thin, adamant, bedrock;
    instant.name = "instant";
    instant.activationEnergy = 0.0;
    thin.name = "thin";
    thin.activationEnergy = 0.05;
    // A 3 degree dip: the thin bed crosses the rock lattice's rows, sampled where it holds a
    // voxel centre and missing where it falls between two.
    thin.topKind = LayerTopKind::Elevation;
    thin.topElevation = kSurface - 0.1;
    thin.dipDegrees = 3.0;
    thin.dipDirectionDegrees = 90.0;
    thin.thickness = ThinThickness(d);
    adamant.name = "adamant";
    adamant.activationEnergy = std::numeric_limits<double>::infinity();
    bedrock.name = "bedrock";
    bedrock.erodible = false;
    bedrock.topKind = LayerTopKind::Elevation;
    bedrock.topElevation = kSurface - 0.4;
    c.layers = {instant, thin, adamant, bedrock};
    return c;
}

/// E0 = 0 through the strata model: its error (it wants a positive energy), empty if accepted.
std::string StrataModelRefusal(const std::vector<LayerSpec>& layers) {
    std::string refusal;
    try {
        StrataModel model(layers, 1);
    } catch (const Error& e) {
        refusal = e.what();
    }
    return refusal;
}

/// The built scene, its rock particles per bed, and whether the thin bed was reported.
struct StrataScene {
    BuiltScene scene;
    size_t perLayer[4] = {0, 0, 0, 0};
    bool thinReported = false;
};

/// The core takes E0 = 0 as given: the scene is sampled with a placeholder and the instant
/// bed's erodible particles get E0 = 0 before the run.
StrataScene BuildStrataScene(SceneConfig c, Backend backend) {
    c.layers[kInstant].activationEnergy = 1.0;
    const Heightfield hf = MakeHeightfield(31, 21, 0.05, [&](double, double) { return kSurface; });
    StrataScene s;
    s.scene = BuildScene(c, hf, backend);
    HostParticles& p = s.scene.particles;
    for (size_t i = 0; i < p.size(); ++i) {
        if (KindOf(p.pos[i]) != int(ParticleKind::Solute)) continue;
        const int layer = p.layer[i];
        if (layer == kInstant && p.activation[i] != FLT_MAX) p.activation[i] = 0.0f;
        if (layer >= 0 && layer < 4) ++s.perLayer[layer];
    }
    const std::vector<std::string>& thin = s.scene.thinLayers;
    s.thinReported = std::find(thin.begin(), thin.end(), "thin") != thin.end();
    return s;
}

/// The instant bed step by step: its particles a fluid particle touches in one snapshot are
/// exactly those that dissolve in the next step (the core dissolves with the positions the
/// step starts from, i.e. the previous snapshot's).
struct InstantBedWatch {
    float h = 0.0f;                  ///< the support radius
    std::vector<int> touchedBefore;  ///< per particle: FluidCells::Touches at the last snapshot
    std::vector<int> kindBefore;
    long dissolvedUntouched = 0, dissolved = 0, borderline = 0;
    long touchedSteps = 0;  ///< snapshots in which a fluid particle touched the bed

    void Sample(const HostParticles& snap) {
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
            dissolved += gone;
            if (touchedBefore[i] == -1) {
                ++borderline;
            } else if (touchedBefore[i] == 0 && gone) {
                ++dissolvedUntouched;
            }
        }
        touchedSteps += any;
        touchedBefore = std::move(touched);
        kindBefore = std::move(kind);
    }
};

/// The beds at the end of the run.
struct EndOfRun {
    size_t adamantDissolved = 0, adamantWetted = 0, adamantErodible = 0, instantLeft = 0;
    float adamantProgress = 0.0f;  ///< largest dissolved fraction in the adamant bed
};

/// The infinitely hard bed: none dissolved, though the water reached it.
EndOfRun TallyEndOfRun(const HostParticles& last, float h) {
    EndOfRun e;
    const FluidCells lastCells(last, h);
    for (size_t i = 0; i < last.size(); ++i) {
        const int layer = last.layer[i];
        if (layer == kAdamant && last.activation[i] != FLT_MAX) {
            ++e.adamantErodible;
            e.adamantDissolved += last.dissolvedAt[i] >= 0.0f;
            e.adamantWetted += lastCells.Touches(Xyz(last.pos[i])) == 1;
            e.adamantProgress = std::max(e.adamantProgress, last.energy[i]);
        }
        if (layer == kInstant && last.activation[i] == 0.0f)
            e.instantLeft += KindOf(last.pos[i]) == int(ParticleKind::Solute);
    }
    return e;
}

std::string StrataHeader(const StrataScene& s, double d, Backend backend) {
    std::ostringstream t;
    t << "hard-strata: " << DescribeParticleCounts(s.scene.counts) << ", spacing " << d
      << " m, 0.5 m of still water over four beds, " << kDuration << " s, device "
      << DeviceDescription(backend) << "\n";
    t << "  bed       E0_m2/s2  thickness_m      rock_particles\n";
    t << "  instant   0         0.10-0.18        " << s.perLayer[kInstant] << "\n";
    t << "  thin      0.05      " << ThinThickness(d) << " (0.4 d)  " << s.perLayer[kThin]
      << (s.thinReported ? "  reported thinner than the spacing" : "  NOT reported") << "\n";
    t << "  adamant   inf       to the bedrock   " << s.perLayer[kAdamant] << "\n";
    t << "  bedrock   -         -                " << s.perLayer[kBedrock] << "\n";
    return t.str();
}

void JudgeStrata(HardCaseReport& rep, const StrataScene& s, const std::string& refusal,
                 const InstantBedWatch& w, const EndOfRun& e) {
    const RunRecord& run = rep.runs.back();
    rep.Check("thin bed reported", s.thinReported, "1 (in the scene's thin-layer warnings)",
              s.thinReported);
    const bool named = refusal.find("activation_energy") != std::string::npos;
    rep.Check("E0 = 0 in the strata model refused naming the key", named,
              "1 (a clear error, not a silent run)", named);
    rep.CheckClean(run);
    rep.Check("E0 = 0: dissolved in still water", double(w.dissolved), "> 0 particles",
              w.dissolved > 0);
    rep.Check("E0 = 0: dissolved without contact", double(w.dissolvedUntouched), "0 particles",
              w.dissolvedUntouched == 0);
    rep.Check("E0 = inf: dissolved", double(e.adamantDissolved), "0, with the bed wetted",
              e.adamantDissolved == 0 && e.adamantWetted > 0);
    rep.Check("mean compression", run.worstMeanCompression, "<= 0.01 (WCSPH, M^2 at c0 = 10 v)",
              run.worstMeanCompression <= 0.01);
    // The column landing on the hard bed is an impact: its worst particle is bounded by the
    // water hammer of the fastest flow.
    const double hammer = WaterHammerCompression(s.scene.sim.sph, run.maxSpeed);
    rep.Check("worst particle compression", run.worstCompression,
              "<= water hammer at vmax = " + FormatNumber(hammer, 3),
              run.worstCompression <= hammer);
}

std::string StrataNotes(const StrataScene& s, const std::string& refusal, const RunRecord& run,
                        const InstantBedWatch& w, const EndOfRun& e) {
    std::ostringstream n;
    n << "  strata model on E0 = 0: " << (refusal.empty() ? "accepted" : refusal) << "\n";
    n << "  E0 = 0: " << w.dissolved << " of " << s.perLayer[kInstant] << " dissolved, "
      << e.instantLeft << " left (never reached), in contact during " << w.touchedSteps << " of "
      << run.steps << " steps; " << w.borderline << " contacts within round-off of h not judged\n";
    n << "  E0 = inf: " << e.adamantWetted << " of " << e.adamantErodible
      << " particles (the shell below excluded) wetted at the end (largest dissolved fraction "
      << e.adamantProgress << "), none may dissolve\n";
    return n.str();
}
}  // namespace

HardCaseReport MeasureHardStrata(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 20;
    const double d = 1.0 / res;  // particles per metre
    const SceneConfig c = StrataConfig(d, options.cfl);
    HardCaseReport rep;
    rep.name = "hard-strata";
    const std::string refusal = StrataModelRefusal(c.layers);
    const StrataScene s = BuildStrataScene(c, options.backend);

    InstantBedWatch watch;
    watch.h = s.scene.sim.sph.supportRadius;
    MonitorOptions m;
    m.sampleSteps = 1;
    m.zRef = float(kSurface);
    m.onSample = [&](const Simulation&, const HostParticles& snap, const FluidStats&) {
        watch.Sample(snap);
    };
    rep.runs.push_back(RunMonitored("still water", s.scene.sim, s.scene.particles, kDuration, m));
    const RunRecord& run = rep.runs.back();
    const EndOfRun end = TallyEndOfRun(run.last, watch.h);

    rep.header = StrataHeader(s, d, options.backend);
    JudgeStrata(rep, s, refusal, watch, end);
    rep.notes = StrataNotes(s, refusal, run, watch, end);
    return rep;
}

}  // namespace strata

// `hard-waves`: violent waves (3x the coastal-arch amplitude, 1 s period instead of 3 s)
// against a vertical cliff of the coastal-arch strata. The run must finish with no NaN, nothing
// lost, and density error and speed bounded.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/format_number.h"
#include "src/scene/scene_builder.h"
#include "src/validation/hard_cases.h"
#include "src/validation/validation_scenes.h"

namespace strata {

namespace {
constexpr double kSeabed = 1.0, kCliffTop = 7.0, kCliffX = 7.0;  ///< m
constexpr double kDuration = 4.0;                                ///< s: four wave periods
constexpr double kG = 9.81;                                      ///< m/s^2

/// The fastest a parcel falls: from the ceiling to the sea bed.
double FallSpeed(const SceneConfig& c) {
    return std::sqrt(2.0 * kG * (c.water.level + c.water.splashHeight - kSeabed));
}

/// The most the forcing adds in a half period: the integral of A sin over it, A T / pi.
double WaveKick(const SceneConfig& c) {
    return c.forces.waveAmplitude * c.forces.wavePeriod / M_PI;
}

/// scenes/hard-waves.toml, `res` particles across the sea's depth.
SceneConfig WavesConfig(int res, float cfl) {
    SceneConfig c = LoadValidationScene("hard-waves");
    c.sim.spacing = (c.water.level - kSeabed) / res;
    // The sound speed follows the fastest flow the scene can have (c0 = 10 max_speed): a parcel
    // falling from the ceiling to the sea bed. The preset's max_speed = 3 m/s is run too (what
    // a user turning only the waves up gets), reported beside it.
    c.sim.maxSpeed = FallSpeed(c);
    if (cfl > 0.0f) c.sim.cfl = cfl;
    return c;
}

/// A 10 x 3 m strip of sea bed ending in a vertical cliff (one 0.1 m cell of slope).
Heightfield CliffStrip() {
    const double cell = 0.1;
    return MakeHeightfield(101, 31, cell,
                           [](double x, double) { return x < kCliffX ? kSeabed : kCliffTop; });
}

std::string WavesHeader(const BuiltScene& scene, const SceneConfig& c, int res, Backend backend) {
    const double c0 = scene.sim.sph.soundSpeed;
    std::ostringstream t;
    t << "hard-waves: " << DescribeParticleCounts(scene.counts) << ", spacing " << c.sim.spacing
      << " m (" << res << " across the 2.5 m depth), waves " << c.forces.waveAmplitude
      << " m/s^2 every " << c.forces.wavePeriod << " s at a vertical cliff, c0 = " << c0 << " m/s, "
      << kDuration << " s, device " << DeviceDescription(backend) << "\n";
    return t.str();
}

void JudgeWaves(HardCaseReport& rep, const SceneConfig& c) {
    const RunRecord& run = rep.runs[0];
    const RunRecord& presetRun = rep.runs[1];
    // A parcel falls at most from the ceiling to the sea bed and the forcing adds at most
    // A T / pi in a half period (the integral of A sin over it): any faster is not physics.
    const double bound = FallSpeed(c) + WaveKick(c);
    rep.Check("mean compression", run.worstMeanCompression, "<= 0.01 (WCSPH, M^2 at c0 = 10 v)",
              run.worstMeanCompression <= 0.01);
    rep.CheckClean(run);
    rep.Check("max speed", run.maxSpeed,
              "<= sqrt(2 g H) + A T / pi = " + FormatNumber(bound, 3) + " m/s",
              run.maxSpeed <= bound);
    rep.Check("worst particle compression", run.worstCompression, "<= 0.05",
              run.worstCompression <= 0.05);
    rep.Check("c0 = 30 m/s: finished clean", presetRun.Clean(), "1", presetRun.Clean());
    rep.Check("c0 = 30 m/s: max speed", presetRun.maxSpeed, "<= " + FormatNumber(bound, 3) + " m/s",
              presetRun.maxSpeed <= bound);
}

std::string WavesNotes(const BuiltScene& scene, const SceneConfig& c, const HardCaseReport& rep) {
    const RunRecord& run = rep.runs[0];
    const RunRecord& presetRun = rep.runs[1];
    const double c0 = scene.sim.sph.soundSpeed;
    const double voxel = std::pow(scene.lattice.spacing, 3);
    std::ostringstream n;
    const double staticAt30 =
        std::pow(1.0 + 7.0 * kG * (c.water.level - kSeabed) / 900.0, 1.0 / 7) - 1;
    n << "  c0 = 30 m/s (the preset's max_speed = 3): density reported, not required; its "
         "hydrostatic compression at the 2.5 m sea bed alone is "
      << staticAt30 << "\n";
    n << "  max speed " << run.maxSpeed << " m/s = " << run.maxSpeed / c0
      << " c0 (the sound speed assumes 0.1)\n";
    for (const RunRecord* r : {&run, &presetRun}) {
        const std::vector<double> gone = DissolvedPerLayer(r->last, scene.strata.count(), voxel);
        n << "  " << r->label << ": dissolved (m^3)";
        for (int i = 0; i < scene.strata.count(); ++i)
            n << " " << scene.strata.layers()[size_t(i)].name << " " << gone[size_t(i)] << ";";
        n << "\n";
    }
    return n.str();
}
}  // namespace

HardCaseReport MeasureHardWaves(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 12;
    const SceneConfig c = WavesConfig(res, options.cfl);
    const Heightfield hf = CliffStrip();
    const BuiltScene scene = BuildScene(c, hf, options.backend);
    // Built again at max_speed 3 (c0 = 30 m/s), not the first scene's particles run at another
    // c0: the hydrostatic start is the Tait compression of its own c0, and water squeezed for
    // c0 = 94 m/s fell onto its own compression at 30 and rang (12.3 m/s against the bound).
    SceneConfig preset = c;
    preset.sim.maxSpeed = 3.0;
    const BuiltScene presetScene = BuildScene(preset, hf, options.backend);

    MonitorOptions m;
    m.sampleInterval = 0.02;
    m.zRef = float(kSeabed);
    HardCaseReport rep;
    rep.name = "hard-waves";
    rep.runs.push_back(RunMonitored("waves", scene.sim, scene.particles, kDuration, m));
    rep.runs.push_back(
        RunMonitored("waves, c0 = 30 m/s", presetScene.sim, presetScene.particles, kDuration, m));
    rep.header = WavesHeader(scene, c, res, options.backend);
    JudgeWaves(rep, c);
    rep.notes = WavesNotes(scene, c, rep);
    return rep;
}

}  // namespace strata

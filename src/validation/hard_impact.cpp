// `hard-impact`: a block of water released 4 m above a rock floor falls freely and slams into it
// at sqrt(2 g H) = 8.9 m/s (quasi-2-D, periodic in y). It must survive: no NaN, no energy
// created, compression within the water hammer of the impact, splash speeds bounded.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/format_number.h"
#include "src/scene/lattice.h"
#include "src/validation/hard_cases.h"
#include "src/validation/validation_scenes.h"

namespace strata {

namespace {
constexpr float kBlock = 0.5f;  ///< m: side of the block (x and z)
constexpr float kDrop = 4.0f;   ///< m: the block's bottom above the rock
constexpr float kG = 9.81f;     ///< m/s^2

/// The rock floor, the block above it and the walls; the solver settings of the impact.
struct ImpactScene {
    float d = 0.0f;        ///< m: the spacing
    float rockE0 = 0.0f;   ///< m^2/s^2: the rock's activation energy
    size_t rock = 0;       ///< rock particles
    double vImpact = 0.0;  ///< m/s: sqrt(2 g H)
    HostParticles particles;
    SimulationConfig config;
};

ImpactScene BuildImpact(int res, const ValidationOptions& options) {
    ImpactScene s;
    const float d = s.d = kBlock / float(res);
    const float thickness = 8.0f * d;  // periodic in y
    const float width = 4.0f * kBlock, top = kDrop + kBlock + 0.5f;
    const float x0 = 0.5f * (width - kBlock);
    // The domain's floor is the rock's top (z = 0): three rows of erodible rock over two of
    // bedrock, on the fluid lattice so the water meets it as it meets a wall.
    const Box domain{{0, 0, 0}, {width, thickness, top}};
    // The rock is the cap sandstone of the hard cases' coastal beds (surface model, m^2/s^2).
    s.rockE0 = float(LoadValidationScene("hard-waves").layers.front().activationEnergy);
    HostParticles& particles = s.particles;
    AddLattice(particles, Box{{0, 0, -3 * d}, {width, thickness, 0}}, d, ParticleKind::Solute, 0,
               s.rockE0);
    AddLattice(particles, Box{{0, 0, -5 * d}, {width, thickness, -3 * d}}, d,
               ParticleKind::Boundary, 1);
    s.rock = particles.Count(ParticleKind::Solute);
    AddLattice(particles, Box{{x0, 0, kDrop}, {x0 + kBlock, thickness, kDrop + kBlock}}, d,
               ParticleKind::Fluid);
    WallFaces faces;
    faces.yLo = faces.yHi = faces.zLo = false;
    AddBoxWalls(particles, domain, d, 2, faces);

    s.vImpact = std::sqrt(2.0 * kG * kDrop);
    SimulationConfig& config = s.config;
    config.backend = options.backend;
    config.sph = MakeSphParams(d, float(s.vImpact), domain);  // c0 = 10 v_impact
    config.sph.periodicY = true;
    // Viscous water, no-slip side walls (the rock is free-slip), and Monaghan's alpha at 0.05:
    // the impact is the hardest flow of the hard cases. Measured at CI size (L/d = 10), energy
    // gained and fastest splash: 0.29 of E_pot and 47 m/s with nu = nu_b = 0 and alpha = 0.02;
    // with nu = nu_b = kHardCaseViscosity, 0.06 and 41 m/s at alpha = 0.01, 0.009 and 36 m/s at
    // 0.02, none and 21 m/s (2.3 x the impact speed) at 0.05.
    config.sph.viscosity = config.sph.wallViscosity = kHardCaseViscosity;
    config.sph.viscosityAlpha = 0.05f;
    if (options.cfl > 0.0f) config.sph.cflNumber = options.cfl;
    config.dissolution.enabled = true;
    config.dissolution.soluteSpacing = d;
    return s;
}

/// Contact: the first sample with fluid within one support radius of the rock's top row
/// (at -d/2). Until then the block falls freely: every particle at g t.
struct ContactWatch {
    float contactZ = 0.0f;
    double contactTime = -1.0, contactSpeed = 0.0, freeFallError = 0.0;

    void Sample(const Simulation& s, const HostParticles& snap, const FluidStats& f) {
        if (contactTime >= 0.0) return;
        float lowest = 1e30f;
        for (size_t i = 0; i < snap.size(); ++i)
            if (KindOf(snap.pos[i]) == int(ParticleKind::Fluid))
                lowest = std::min(lowest, snap.pos[i].z);
        if (s.time() > 0.0)
            freeFallError = std::max(freeFallError, std::fabs(f.maxSpeed / (kG * s.time()) - 1.0));
        if (lowest < contactZ) {
            contactTime = s.time();
            contactSpeed = f.maxSpeed;
        }
    }
};

/// The fall and the impact, sampled every 4 steps.
RunRecord RunImpact(const ImpactScene& scene, ContactWatch& watch, double endTime) {
    watch.contactZ = scene.config.sph.supportRadius - 0.5f * scene.d;
    MonitorOptions m;
    m.sampleSteps = 4;  // about 1 ms: the water hammer crosses the block in 6 ms
    m.zRef = 0.0f;
    m.onSample = [&](const Simulation& s, const HostParticles& snap, const FluidStats& f) {
        watch.Sample(s, snap, f);
    };
    return RunMonitored("impact", scene.config, scene.particles, endTime, m);
}

std::string ImpactHeader(const ImpactScene& scene, const RunRecord& run, int res, double endTime,
                         Backend backend) {
    std::ostringstream t;
    t << "hard-impact: a " << kBlock << " m block of water (" << run.fluid
      << " fluid particles, spacing " << scene.d << " m, " << res << " across) released " << kDrop
      << " m above " << scene.rock << " rock particles (E0 = " << scene.rockE0
      << " m^2/s^2), quasi-2-D; c0 = " << scene.config.sph.soundSpeed << " m/s, " << endTime
      << " s, device " << DeviceDescription(backend) << "\n";
    return t.str();
}

void JudgeImpact(HardCaseReport& rep, const ImpactScene& scene, const ContactWatch& watch) {
    const RunRecord& run = rep.runs.back();
    const SphParams& sph = scene.config.sph;
    // The water hammer of the impact speed is 7.9 % at c0 = 10 v; the splash jets are faster
    // than the block and hit the side walls, so the bound is the hammer of the fastest flow.
    const double hammer = WaterHammerCompression(sph, run.maxSpeed);
    // The fastest a splash can leave: the impact speed plus the Bernoulli speed of the water
    // hammer's pressure, sqrt(2 c0 v) (the jets of a flat impact are driven by that pressure).
    const double jetBound = scene.vImpact + std::sqrt(2.0 * sph.soundSpeed * scene.vImpact);
    rep.CheckClean(run);
    rep.Check("free fall |v / (g t) - 1| before contact", watch.freeFallError, "<= 0.01",
              watch.contactTime > 0.0 && watch.freeFallError <= 0.01);
    rep.Check("energy above its start", run.EnergyGrowth(), "<= 0.01 of E_pot (none created)",
              run.EnergyGrowth() <= 0.01);
    rep.Check(
        "worst particle compression", run.worstCompression,
        "<= water hammer at vmax, (1 + gamma vmax / c0)^(1/gamma) - 1 = " + FormatNumber(hammer, 3),
        run.worstCompression <= hammer);
    rep.Check("max speed", run.maxSpeed,
              "<= v + sqrt(2 c0 v) = " + FormatNumber(jetBound, 3) + " m/s (splash jets)",
              run.maxSpeed <= jetBound);
}

std::string ImpactNotes(const ImpactScene& scene, const ContactWatch& watch, const RunRecord& run) {
    size_t dissolved = 0;
    for (size_t i = 0; i < run.last.size(); ++i) dissolved += run.last.dissolvedAt[i] >= 0.0f;
    const double vImpact = scene.vImpact;
    std::ostringstream n;
    n << "  impact speed at first contact (t = " << watch.contactTime << " s) "
      << watch.contactSpeed << " m/s vs sqrt(2 g H) = " << vImpact << " m/s; max speed "
      << run.maxSpeed << " m/s = " << run.maxSpeed / vImpact << " sqrt(2 g H)\n";
    n << "  worst compression at t = " << run.worstCompressionTime
      << " s (the water hammer of the impact speed alone is "
      << WaterHammerCompression(scene.config.sph, vImpact) << "); worst mean "
      << run.worstMeanCompression << "; rock dissolved by the impact: " << dissolved << " of "
      << scene.rock << " particles\n";
    return n.str();
}
}  // namespace

HardCaseReport MeasureHardImpact(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 20;
    const ImpactScene scene = BuildImpact(res, options);
    const double fallTime = std::sqrt(2.0 * kDrop / kG);
    const double endTime = fallTime + 0.4;
    HardCaseReport rep;
    rep.name = "hard-impact";
    ContactWatch watch;
    rep.runs.push_back(RunImpact(scene, watch, endTime));
    const RunRecord& run = rep.runs.back();
    rep.header = ImpactHeader(scene, run, res, endTime, options.backend);
    JudgeImpact(rep, scene, watch);
    rep.notes = ImpactNotes(scene, watch, run);
    return rep;
}

}  // namespace strata

// The stirred tank, the rock shapes of Fig. 4 and the dissolved-volume record of a run.
#include "src/calibrate/stirred_tank.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "cuda/simulation.h"
#include "src/common/choice.h"
#include "src/common/error.h"
#include "src/scene/lattice.h"

namespace strata {

namespace {
constexpr float kPi = 3.14159265358979f;

// The water's motion. The current runs at kFlowSpeed (governed, so it settles instead of
// accelerating in the periodic tank); the wave's velocity amplitude is A T / (2 pi).
constexpr float kFlowSpeed = 0.5f;         // m/s
constexpr float kCurrentPush = 4.0f;       // m/s^2 while below kFlowSpeed
constexpr float kWaveSpeed = 0.35f;        // m/s, cross-flow amplitude
constexpr float kWavePeriod = 0.4f;        // s: two passes of the flow past the rock
constexpr float kExpectedMaxSpeed = 1.0f;  // m/s, flow accelerated around the rock: c0 = 10 m/s
// Stirring::Rotating: the flow's speed and its period of turning. One turn in 0.2 s, one flow
// past the rock at kFlowSpeed, so that even the first tenth of a rock to go (~0.03 s at the
// softest E0) meets the flow from a range of directions; the water's excursion U T / (2 pi) is
// 0.16 L (Keulegan-Carpenter number U T / L = 1): an oscillating flow with no settled wake.
constexpr float kRotatingPeriod = 0.2f;  // s
// The plane of turning, normal to (1, 1, 1): an orthonormal pair in it.
constexpr Vec3 kTurnA{0.70710678f, -0.70710678f, 0.0f};
constexpr Vec3 kTurnB{0.40824829f, 0.40824829f, -0.81649658f};
// The tank is closed, and the rock it dissolves (8 % of the water's volume) must be filled by
// the water expanding: a linear equation of state (gamma = 1, the sound speed c0 at any
// density) with a background pressure of 0.1 rho0 c0^2 keeps the pressure positive, and the
// water against the rock, down to 0.9 rho0. (With Tait's gamma = 7 and 1 % overfill, voids
// opened on the rock once 1 % had dissolved and the wetted area fell to half the sphere's.)
constexpr float kBackgroundPressureFactor = 0.1f;
// The water's viscosity: Re = U L / nu = 50 at the current's speed past the rock, at every
// resolution (the artificial viscosity, alpha h c0 / 10, is off: it would add 25 % of this at
// L/d = 8 and half that at 16).
constexpr float kViscosity = 1.0e-3f;  // m^2/s
// The surface model's rate constant: the sphere's T95 is ~0.5 s (2-3 flows past it) at the
// reference E0.
constexpr float kDissolutionRate = 0.15f;  // m/s
// Under Stirring::Rotating the water near the rock is slower on average (no settled current): Z
// chosen for the same ~0.5 s at the reference E0 (0.15 m/s gave 0.65 s at L/d = 8, 0.74 at 16).
constexpr float kRotatingDissolutionRate = 0.2f;  // m/s
constexpr double kMaxRunTime = 10.0;              // s: a rock still there by then fails its check

// Spiky cube: a core cube of side c with a square spike (side s, length l) on every face,
// scaled by k to unit volume: V = (c^3 + 6 s^2 l) k^3 = 1, S = (6 c^2 + 24 s l) k^2.
constexpr double kSpikyCore = 0.75, kSpikySide = 0.5, kSpikyLength = 0.375;
double SpikyScale() {
    const double v = std::pow(kSpikyCore, 3) + 6.0 * kSpikySide * kSpikySide * kSpikyLength;
    return std::pow(v, -1.0 / 3.0);
}
const double kSphereRadius = std::cbrt(3.0 / (4.0 * kPi));
const double kCylinderRadius = std::cbrt(1.0 / (2.0 * kPi));  // height = diameter
// Plate: side a, thickness a / 5, unit volume: a^3 / 5 = 1.
const double kPlateSide = std::cbrt(5.0);

/// Uniform in [-1, 1) from a seed and an index (splitmix64: the same bits on every platform).
float SignedHash(uint64_t seed, uint64_t index) {
    uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return float(double(z >> 11) * 0x1.0p-53 * 2.0 - 1.0);
}

/// Moves every fluid particle by up to jitter per axis, seeded by the realization.
void PerturbFluid(HostParticles& p, size_t first, size_t count, int realization, float jitter) {
    const uint64_t seed = uint64_t(realization);
    for (size_t i = first; i < first + count; ++i) {
        p.pos[i].x += jitter * SignedHash(seed, 3 * i);
        p.pos[i].y += jitter * SignedHash(seed, 3 * i + 1);
        p.pos[i].z += jitter * SignedHash(seed, 3 * i + 2);
    }
}

/// Rounds a length in units of L to a whole number of fluid spacings (at least `minimum`).
int Cells(float lengthL, int resolution, int minimum = 1) {
    return std::max(minimum, int(std::lround(lengthL * float(resolution))));
}

/// Where the tank's particles go: the spacings, the tank and the box holding the rock.
struct TankGeometry {
    float d = 0.0f;   ///< fluid spacing
    float ds = 0.0f;  ///< solute spacing
    Box domain;
    Vec3 centre{};  ///< the rock's centre (m)
    Box rockBox;
};

TankGeometry LayOutTank(const TankSetup& tank, const RockSpec& rock) {
    TankGeometry g;
    const int res = tank.resolution;
    const float d = g.d = kRockLength / float(res);
    g.ds = d / float(tank.soluteRefinement);
    // Even cell counts put the centre on a lattice corner: symmetric shapes sample symmetrically.
    g.domain =
        Box{{0, 0, 0},
            {2 * Cells(0.5f * tank.size.x, res, 2) * d, 2 * Cells(0.5f * tank.size.y, res, 2) * d,
             2 * Cells(0.5f * tank.size.z, res) * d}};
    const Vec3 centre = g.centre = {Cells(rock.centre.x, res) * d, Cells(rock.centre.y, res) * d,
                                    Cells(rock.centre.z, res, 0) * d};
    const float half = std::ceil(rock.radius * float(res)) * d;
    g.rockBox = Box{{centre.x - half, centre.y - half, std::max(0.0f, centre.z - half)},
                    {centre.x + half, centre.y + half, std::min(g.domain.hi.z, centre.z + half)}};
    return g;
}

/// The rock's layer at x (m), or -1 outside the rock or the tank.
int LayerAt(const TankGeometry& g, const RockSpec& rock, Vec3 x) {
    if (!g.domain.Contains(x)) return -1;
    return rock.layerAt((1.0f / kRockLength) * (x - g.centre));
}

/// The fluid takes the fluid-lattice cells whose centres lie outside the rock; the rock
/// takes the others whole, at any solute spacing: a solute point belongs to the layer at the
/// centre of the fluid cell holding it. Classifying each point of a finer solute lattice by
/// itself would put 5 % more rock (L/d = 8, d/2) inside cells the water already fills, and
/// those doubly covered particles, nearest the water, dissolve first.
int CellLayerAt(const TankGeometry& g, const RockSpec& rock, Vec3 x) {
    const float d = g.d;
    const Box& domain = g.domain;
    auto cell = [d](float lo, float v) { return lo + (std::floor((v - lo) / d) + 0.5f) * d; };
    return LayerAt(g, rock,
                   {cell(domain.lo.x, x.x), cell(domain.lo.y, x.y), cell(domain.lo.z, x.z)});
}

/// The rock (creation order first), the water around it moving at the start and the walls.
void SampleTank(TankScene& scene, const TankGeometry& g, const TankSetup& tank,
                const RockSpec& rock) {
    const float d = g.d;
    HostParticles& p = scene.particles;
    AddLattice(p, g.rockBox, g.ds, ParticleKind::Solute, 0, 0.0f,
               [&](Vec3 x) { return CellLayerAt(g, rock, x) >= 0; });
    scene.rockCount = p.size();
    if (scene.rockCount == 0) throw Error("dissolution scene", "the rock has no particles");
    for (size_t i = 0; i < scene.rockCount; ++i) {
        p.layer[i] = CellLayerAt(g, rock, Xyz(p.pos[i]));
        p.activation[i] = rock.activation.at(size_t(p.layer[i]));
    }
    scene.fluidCount = AddLattice(p, g.domain, d, ParticleKind::Fluid, -1, 0.0f,
                                  [&](Vec3 x) { return LayerAt(g, rock, x) < 0; });
    if (tank.realization > 0)
        PerturbFluid(p, scene.rockCount, scene.fluidCount, tank.realization,
                     kRealizationJitter * d);
    const bool rotating = tank.stirring == Stirring::Rotating;
    if (!rotating) {
        WallFaces faces;
        faces.xLo = faces.xHi = faces.yLo = faces.yHi = false;
        faces.zHi = true;  // the lid: the tank is completely filled
        scene.boundaryCount = AddBoxWalls(p, g.domain, d, 2, faces);
    }

    const bool waves = tank.stirring == Stirring::CurrentAndWaves;
    // v_y(0) = -U_w makes the wave's velocity -U_w cos(2 pi t / T): zero mean, no drift. Under
    // rotation a(t) = A (sin(w t) a + cos(w t) b) integrates to U (-cos(w t) a + sin(w t) b)
    // from v(0) = -U a, with U = A / w.
    const Vec3 v0 =
        rotating ? (-kFlowSpeed) * kTurnA : Vec3{kFlowSpeed, waves ? -kWaveSpeed : 0.0f, 0.0f};
    for (size_t i = scene.rockCount; i < scene.rockCount + scene.fluidCount; ++i)
        p.vel[i] = {v0.x, v0.y, v0.z, 0.0f};
}

/// The tank's water (see TankSetup) and the forces that stir it.
void ConfigureTank(SimulationConfig& config, const TankGeometry& g, const TankSetup& tank) {
    const Box& domain = g.domain;
    const bool rotating = tank.stirring == Stirring::Rotating;
    const bool waves = tank.stirring == Stirring::CurrentAndWaves;
    config.backend = tank.backend;
    config.sph = MakeSphParams(g.d, kExpectedMaxSpeed, domain);
    config.sph.periodicX = config.sph.periodicY = true;
    config.sph.periodicZ = rotating;
    config.sph.gravity = {0, 0, 0};
    config.sph.gamma = 1.0f;
    config.sph.backgroundPressure = kBackgroundPressureFactor * config.sph.restDensity *
                                    config.sph.soundSpeed * config.sph.soundSpeed;
    config.sph.viscosity = kViscosity;
    config.sph.viscosityAlpha = 0.0f;
    config.sph.wallViscosity = kViscosity;
    config.dissolution.rate = rotating ? kRotatingDissolutionRate : kDissolutionRate;
    config.sph.cflNumber *= tank.dtScale;
    config.sph.forceNumber *= tank.dtScale;
    config.sph.dtMax *= tank.dtScale;
    config.dissolution.soluteSpacing = g.ds;
    if (tank.faceFilter > 0.0f)
        config.dissolution.faceFilter = MakeKernelConstants(tank.faceFilter * kRockLength);
    const Box everywhere{{domain.lo.x - 1, domain.lo.y - 1, domain.lo.z - 1},
                         {domain.hi.x + 1, domain.hi.y + 1, domain.hi.z + 1}};
    if (!rotating) config.forces.current = {true, everywhere, {kCurrentPush, 0, 0}, kFlowSpeed};
    if (rotating) {
        config.forces.waves.enabled = true;
        config.forces.waves.region = everywhere;
        config.forces.waves.direction = kTurnA;
        config.forces.waves.quadrature = kTurnB;
        config.forces.waves.amplitude = 2.0f * kPi * kFlowSpeed / kRotatingPeriod;
        config.forces.waves.period = kRotatingPeriod;
    }
    if (waves) {
        config.forces.waves.enabled = true;
        config.forces.waves.region = everywhere;
        config.forces.waves.direction = {0, 1, 0};
        config.forces.waves.amplitude = 2.0f * kPi * kWaveSpeed / kWavePeriod;
        config.forces.waves.period = kWavePeriod;
    }
}

/// Spin-up over one whole wave period, so the wave's phase runs on when time restarts at 0.
void SpinUp(TankScene& scene, bool rotating) {
    SimulationConfig& config = scene.config;
    HostParticles& p = scene.particles;
    SimulationConfig still = config;
    still.dissolution.enabled = false;
    Simulation spin(still, p);
    spin.AdvanceTo(rotating ? kRotatingPeriod : kWavePeriod);
    scene.spinUpSteps = spin.stats().steps;
    p = spin.Snapshot();
    p.density.clear();
    config.dissolution.enabled = true;
}
}  // namespace

double DissolutionRun::FractionAt(double t) const {
    const auto end = std::upper_bound(seriesTime.begin(), seriesTime.end(), t);
    if (end == seriesTime.begin()) return 0.0;
    return seriesFraction[size_t(end - seriesTime.begin()) - 1];
}

double DissolutionRun::TimeToFraction(double f) const {
    if (f <= 0.0) return 0.0;
    const auto it = std::lower_bound(seriesFraction.begin(), seriesFraction.end(), f - 1e-12);
    if (it == seriesFraction.end()) return std::numeric_limits<double>::quiet_NaN();
    const size_t k = size_t(it - seriesFraction.begin());
    if (k == 0) return seriesTime[0];
    const double f0 = seriesFraction[k - 1], f1 = seriesFraction[k];
    const double w = f1 > f0 ? std::clamp((f - f0) / (f1 - f0), 0.0, 1.0) : 1.0;
    return seriesTime[k - 1] + w * (seriesTime[k] - seriesTime[k - 1]);
}

double DissolutionRun::MeanTimeOfFirst(double f) const {
    if (!(f > 0.0) || seriesFraction.empty() || seriesFraction.back() < f - 1e-12)
        return std::numeric_limits<double>::quiet_NaN();
    // (1/f) * integral of t dF over F in [0, f], each step's volume at its midpoint.
    double sum = 0.0;
    for (size_t k = 1; k < seriesFraction.size(); ++k) {
        const double f0 = seriesFraction[k - 1], f1 = std::min(seriesFraction[k], f);
        if (f1 > f0) sum += (f1 - f0) * 0.5 * (seriesTime[k - 1] + seriesTime[k]);
        if (seriesFraction[k] >= f) break;
    }
    return sum / f;
}

void DissolutionRun::Record(double time, double fraction) {
    seriesTime.push_back(time);
    // Rounding of the ordered volume sum must not make the record step back.
    seriesFraction.push_back(seriesFraction.empty() ? fraction
                                                    : std::max(fraction, seriesFraction.back()));
}

std::string DissolutionRun::Describe() const {
    std::ostringstream s;
    s << RockCount() << " rock particles (spacing " << soluteSpacing << " m), " << fluidCount
      << " fluid + " << boundaryCount << " wall particles (spacing " << fluidSpacing << " m), "
      << spinUpSteps << " + " << steps << " steps (spin-up + dissolution) to t = " << endTime
      << " s, dt " << dtMin << ".." << dtMax << " s, max |v| " << maxSpeed << " m/s";
    return s.str();
}

TankScene BuildTank(const TankSetup& tank, const RockSpec& rock) {
    const TankGeometry g = LayOutTank(tank, rock);
    TankScene scene;
    SampleTank(scene, g, tank, rock);
    ConfigureTank(scene.config, g, tank);
    SpinUp(scene, tank.stirring == Stirring::Rotating);
    return scene;
}

DissolutionRun DissolveTank(const TankScene& scene, const RunLimits& limits) {
    Simulation sim(scene.config, scene.particles);
    const size_t rockCount = scene.rockCount;
    DissolutionRun run;
    const double initial = sim.SoluteVolume();
    run.Record(0.0, 0.0);
    sim.AdvanceTo(limits.maxTime, [&](const Simulation& s) {
        run.Record(s.time(), 1.0 - s.SoluteVolume() / initial);
        return run.seriesFraction.back() < limits.stopFraction;
    });

    const HostParticles snap = sim.Snapshot();
    run.fluidSpacing = scene.config.sph.spacing;
    run.soluteSpacing = scene.config.dissolution.soluteSpacing;
    run.fluidCount = scene.fluidCount;
    run.boundaryCount = scene.boundaryCount;
    run.spinUpSteps = scene.spinUpSteps;
    for (size_t i = 0; i < rockCount; ++i) {
        run.rockPos.push_back(Xyz(scene.particles.pos[i]));
        run.rockLayer.push_back(scene.particles.layer[i]);
        run.dissolvedAt.push_back(snap.dissolvedAt[i]);
        const bool surface = scene.config.dissolution.model == DissolutionModel::Surface;
        run.goneFraction.push_back(snap.dissolvedAt[i] >= 0.0f ? 1.0f
                                   : surface                   ? std::min(snap.energy[i], 1.0f)
                                                               : 0.0f);
    }
    run.endTime = sim.time();
    run.steps = sim.stats().steps;
    run.dtMin = sim.stats().dtMin;
    run.dtMax = sim.stats().dtMax;
    run.maxSpeed = sim.stats().maxSpeed;
    return run;
}

namespace {
constexpr Choice<RockShape> kShapes[] = {{"sphere", RockShape::Sphere},
                                         {"cube", RockShape::Cube},
                                         {"spiky", RockShape::SpikyCube},
                                         {"cylinder", RockShape::Cylinder},
                                         {"plate", RockShape::Plate}};
}  // namespace

const char* RockShapeName(RockShape shape) { return ChoiceName(kShapes, shape, "?"); }

RockShape ParseRockShape(const std::string& name) {
    return ParseChoice(kShapes, name, "shape", "shape");
}

double UnitSurfaceArea(RockShape shape) {
    switch (shape) {
        case RockShape::Sphere:
            return 4.0 * kPi * kSphereRadius * kSphereRadius;
        case RockShape::Cube:
            return 6.0;
        case RockShape::SpikyCube: {
            const double k = SpikyScale();
            return (6.0 * kSpikyCore * kSpikyCore + 24.0 * kSpikySide * kSpikyLength) * k * k;
        }
        case RockShape::Cylinder:
            return 6.0 * kPi * kCylinderRadius * kCylinderRadius;
        case RockShape::Plate:
            return 2.0 * kPlateSide * kPlateSide + 4.0 * kPlateSide * kPlateSide / 5.0;
    }
    return 0.0;
}

bool InsideRockShape(RockShape shape, Vec3 u) {
    const double ax = std::fabs(u.x), ay = std::fabs(u.y), az = std::fabs(u.z);
    switch (shape) {
        case RockShape::Sphere:
            return Norm2(u) <= kSphereRadius * kSphereRadius;
        case RockShape::Cube:
            return std::max({ax, ay, az}) <= 0.5;
        case RockShape::SpikyCube: {
            const double k = SpikyScale();
            const double core = 0.5 * kSpikyCore * k, side = 0.5 * kSpikySide * k;
            const double tip = core + kSpikyLength * k;
            if (std::max({ax, ay, az}) <= core) return true;
            return (ax <= tip && ay <= side && az <= side) ||
                   (ay <= tip && ax <= side && az <= side) ||
                   (az <= tip && ax <= side && ay <= side);
        }
        case RockShape::Cylinder:
            return u.x * u.x + u.y * u.y <= kCylinderRadius * kCylinderRadius &&
                   az <= kCylinderRadius;
        case RockShape::Plate:
            return std::max(ax, ay) <= 0.5 * kPlateSide && az <= 0.1 * kPlateSide;
    }
    return false;
}

const DissolutionRun& ShapeRuns::Run(const ShapeCase& c) {
    if (const auto it = done_.find(c); it != done_.end()) return it->second;
    ShapeCase flowCase = c;
    flowCase.activation = 0.0f;
    auto built = built_.find(flowCase);
    if (built == built_.end()) {
        TankSetup tank;
        tank.resolution = c.resolution;
        tank.soluteRefinement = c.soluteRefinement;
        tank.dtScale = c.dtScale;
        tank.backend = c.backend;
        tank.realization = c.realization;
        tank.stirring = c.stirring;
        if (c.stirring == Stirring::Rotating) tank.size.z = tank.size.x;  // a periodic cube
        RockSpec rock;
        rock.layerAt = [shape = c.shape](Vec3 u) { return InsideRockShape(shape, u) ? 0 : -1; };
        rock.activation = {0.0f};
        rock.centre = 0.5f * tank.size;
        rock.radius = 0.9f;  // the spiky cube's tips reach 0.754 L, the plate's corners 0.855 L
        built = built_.emplace(flowCase, BuildTank(tank, rock)).first;
    }
    TankScene scene = built->second;
    for (size_t i = 0; i < scene.rockCount; ++i) scene.particles.activation[i] = c.activation;
    DissolutionRun run = DissolveTank(scene, RunLimits{kDissolvedFraction, kMaxRunTime});
    return done_.emplace(c, std::move(run)).first->second;
}

const std::vector<float>& SweepActivations() {
    static const std::vector<float> e0 = {0.05f, 0.1f, 0.15f, 0.2f};
    return e0;
}

}  // namespace strata

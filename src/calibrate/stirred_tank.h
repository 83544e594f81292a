// The stirred tank `strata calibrate` and the dissolution checks measure in: a periodic tank of
// moving water around a fixed rock sampled as solute particles, and the rock's dissolved volume
// against time.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cuda/simulation.h"
#include "src/calibrate/calibration.h"

namespace strata {

/// Reference length L (m): the side of the unit-volume cube; every rock has volume L^3.
constexpr float kRockLength = 0.1f;

/// How the water is kept moving (the driving forces of cuda/sph_params.h).
enum class Stirring {
    /// A governed current along +x plus a sloshing wave along y: the flow past the rock keeps
    /// turning, so the upstream and both side faces are hit in turn (the paper's stirred water).
    CurrentAndWaves,
    /// A governed current along +x only: a river over its bed.
    Current,
    /// Isotropic: the tank periodic on all three axes (no walls), the water driven by a
    /// uniform acceleration turning at constant magnitude in the plane normal to (1, 1, 1), so
    /// the flow past the rock turns through every direction of that plane once per period and
    /// each of the six axis directions meets the rock alike (a cube's faces are equivalent).
    Rotating,
};

/// The tank: periodic in x and y, floor and lid walls (periodic in z too under Stirring::Rotating),
/// completely filled with water. No gravity
/// and no free surface (a fixed rock feels nothing of the hydrostatic pressure, and leaving it
/// out lets the sound speed follow the flow speed alone); instead a background pressure of
/// 0.1 rho0 c0^2 (10 kPa) with a linear equation of state keeps the water against the rock while
/// it expands into the volume the rock leaves. At zero pressure the Tait clamp (no tension)
/// would let the lee side and the hole of every dissolved particle stay empty.
/// Why one rock length: with the kernel's own radius (h = 2 d) e samples the water within two
/// spacings of the face, a layer whose speed changes with the solute lattice under it (the rock
/// at d/2 holds the water off by a few percent of d less than at d): `sampling` then differs by
/// 9 %. Averaged over a fixed radius, e no longer sees that layer: at R = 0.75 / 1 L the
/// solute at d and d/2 differ by 3.4 / 2.2 % (target 3.4 %), d/2 and d/4 by 0.8 / 0.7 % (CUDA,
/// H100, session 12; bench/gpu_face_filter_tanks.sh).
constexpr float kTankFaceFilter = 1.0f;

struct TankSetup {
    int resolution = 8;        ///< fluid particles across L
    int soluteRefinement = 1;  ///< solute lattice spacing = fluid spacing / this
    float dtScale = 1.0f;      ///< multiplies SphParams::cflNumber, forceNumber and dtMax
    Stirring stirring = Stirring::CurrentAndWaves;
    Vec3 size{2.5f, 2.5f, 2.0f};  ///< tank interior in units of L (rounded to even cell counts)
    Backend backend = Backend::Cpu;
    /// 0: the water on its lattice; k > 0: every fluid particle moved by a seeded offset of at
    /// most kRealizationJitter spacings per axis, another realization of the same chaotic flow.
    int realization = 0;
    /// Radius of the face-velocity filter (DissolutionParams::faceFilter) in units of L; 0: the
    /// SPH kernel's. The default, one rock length, measures e in the flow around the rock as a
    /// whole, at every fluid and solute spacing (issue 13; README "Convergence").
    float faceFilter = kTankFaceFilter;
};

/// Start perturbation of a realization, in fluid spacings: far below any length the flow or
/// the rock resolves, so realizations differ only through the flow's chaos.
constexpr float kRealizationJitter = 1e-3f;

/// The rock: which layer a point belongs to, and each layer's activation energy.
struct RockSpec {
    /// Layer index at a point given in units of L relative to `centre`, or -1 outside the rock.
    std::function<int(Vec3)> layerAt;
    std::vector<float> activation;  ///< E0 per layer (m^2/s, the unit of Eq. 3's E_s)
    Vec3 centre{};                  ///< in units of L; snapped to a fluid-lattice corner
    float radius = 1.0f;            ///< half-size (units of L) of a box holding the rock
};

/// When a run ends: once `stopFraction` of the rock volume has dissolved, or at `maxTime`.
struct RunLimits {
    double stopFraction = 0.95;
    double maxTime = 10.0;  ///< s
};

/// A tank ready to dissolve: the water already moving around the rock.
struct TankScene {
    SimulationConfig config;
    HostParticles particles;  ///< rock first (creation order), then fluid, then walls
    size_t rockCount = 0, fluidCount = 0, boundaryCount = 0;
    long spinUpSteps = 0;
};

/// Samples the rock, the water and the walls, then runs the flow with dissolution off for one
/// wave period, so that the rock meets developed flow instead of the impulsive start (whose
/// impact would dissolve the first layer at a rate the stirred water never has again).
TankScene BuildTank(const TankSetup& tank, const RockSpec& rock);

/// What one run measured: every rock particle's initial position, layer and dissolution time,
/// and the dissolved volume fraction after every step.
struct DissolutionRun {
    std::vector<Vec3> rockPos;  ///< initial positions (m)
    std::vector<int> rockLayer;
    std::vector<float> dissolvedAt;  ///< s, -1 for particles still solid at the end
    /// Fraction of each particle's volume gone at the end: 1 once dissolved; under `surface`
    /// the dissolved fraction xi of the particles still there, under `paper` 0 for them.
    std::vector<float> goneFraction;
    /// (time, dissolved volume fraction) from (0, 0) after every step, non-decreasing. Under
    /// the `surface` model the undissolved fractions of the particles still there count, so the
    /// record falls continuously; under `paper` it steps by whole particles.
    std::vector<double> seriesTime, seriesFraction;
    float fluidSpacing = 0, soluteSpacing = 0;
    size_t fluidCount = 0, boundaryCount = 0;
    double endTime = 0;
    long steps = 0, spinUpSteps = 0;
    float dtMin = 0, dtMax = 0, maxSpeed = 0;

    size_t RockCount() const { return rockPos.size(); }
    /// Dissolved volume fraction at time t (the record's last point at or before t).
    double FractionAt(double t) const;
    /// First time the dissolved fraction reaches f (linear between the record's points); NaN
    /// when the run ended before that.
    double TimeToFraction(double f) const;
    /// Mean dissolution time of the first fraction f of the volume to go (NaN when the run
    /// ended before f): a statistic of the whole curve, unlike TimeToFraction's one point.
    double MeanTimeOfFirst(double f) const;
    /// Appends one point of the record.
    void Record(double time, double fraction);
    /// One line: particle counts, spacings, steps and time steps.
    std::string Describe() const;
};

/// Runs a built tank with dissolution on (deterministic: same input, same bits).
DissolutionRun DissolveTank(const TankScene& scene, const RunLimits& limits);

/// The rocks of the paper's Fig. 4, all of volume L^3, and two held out of fits: a cylinder
/// (S close to the sweep's) and a thin square plate, side 5x its thickness, lying flat (S 1.3x
/// the sweep's mean, so a fit where T does not follow S mispredicts it).
enum class RockShape { Sphere, Cube, SpikyCube, Cylinder, Plate };

const char* RockShapeName(RockShape shape);
/// "sphere", "cube", "spiky", "cylinder" or "plate"; throws strata::UsageError otherwise.
RockShape ParseRockShape(const std::string& name);
/// Eq. 7's S for the unit-volume shape, S / V^(2/3) (paper: 4.83, 6.0 and 8.20).
double UnitSurfaceArea(RockShape shape);
/// Whether u (units of L, shape centred at the origin) lies inside the shape.
bool InsideRockShape(RockShape shape, Vec3 u);

/// One run of the stirred tank with a single-material rock of one shape at its centre.
struct ShapeCase {
    RockShape shape = RockShape::Sphere;
    float activation = 0.0f;  ///< E0 (m^2/s)
    int resolution = 8;       ///< fluid particles across L
    int soluteRefinement = 1;
    float dtScale = 1.0f;
    Backend backend = Backend::Cpu;
    int realization = 0;  ///< TankSetup::realization
    Stirring stirring = Stirring::CurrentAndWaves;
    auto operator<=>(const ShapeCase&) const = default;
};

/// Fraction of the rock volume whose dissolution defines the dissolution time T of Eq. 5-7.
/// Not 100 %: the last grains sit in the wake and in the corners between the rock and the
/// sheltered flow, and their times are single-particle noise (a few particles out of a few
/// hundred); at 95 % the shape itself, not a leftover grain, has gone (dissolution testing's
/// usual t95).
constexpr double kDissolvedFraction = 0.95;

/// Shape cases run until kDissolvedFraction of the rock has dissolved, each remembered by the
/// caller that owns this object: runs are deterministic, so a case asked for again is not run
/// again (nor the spun-up flow, shared by every E0 of a shape, resolution and time step). A
/// scene that asks for one case twice, or a test binary whose scenes share cases, shares the
/// runs by sharing one ShapeRuns. Not for concurrent use.
class ShapeRuns {
  public:
    /// The run of case `c`, simulated on the first request; the reference stays valid for the
    /// life of this object.
    const DissolutionRun& Run(const ShapeCase& c);

  private:
    std::map<ShapeCase, TankScene> built_;  ///< keyed with activation 0: shared by all E0
    std::map<ShapeCase, DissolutionRun> done_;
};

/// The stirring of the `shapes` sweep, `calibrate` and `strata calibrate`: Eq. 6 is a statement
/// about area, so the water must not favour some faces over others.
constexpr Stirring kShapeSweepStirring = Stirring::Rotating;

/// The activation energies (m^2/s) of the `shapes` sweep. A factor of 4, the range over which a
/// user tunes a rock's hardness: in this stirred tank (flow 0.5 m/s past a 0.1 m rock, one flow
/// past it every 0.2 s) the rock lasts from about one to eight flows past it; in the rotating
/// tank (Z = 0.2 m/s) the sphere's T95 runs from 0.30 to 1.17 s at L/d = 8.
const std::vector<float>& SweepActivations();

}  // namespace strata

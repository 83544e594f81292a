// Shared set-up of the dissolution validations: a periodic tank of moving water around a fixed
// rock sampled as solute particles, and the rock's dissolved volume against time.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cuda/simulation.h"

namespace strata {

/// Reference length L (m): the side of the unit-volume cube; every rock has volume L^3.
constexpr float kRockLength = 0.1f;

/// How the water is kept moving (cuda/sph_params.h driving forces).
enum class Stirring {
    /// A governed current along +x plus a sloshing wave along y: the flow past the rock keeps
    /// turning, so every side face is hit in turn (the paper's "stirred" water, Fig. 4).
    CurrentAndWaves,
    /// A governed current along +x only: a river over a bed (Fig. 8's layered block).
    Current,
};

/// The tank: periodic in x and y, floor and lid walls, completely filled with water (no free
/// surface and no gravity: a fixed rock feels nothing of the hydrostatic pressure, and leaving
/// it out lets the sound speed follow the flow speed alone).
struct TankSetup {
    int resolution = 8;        ///< fluid particles across L
    int soluteRefinement = 1;  ///< solute lattice spacing = fluid spacing / this
    float dtScale = 1.0f;      ///< multiplies SphParams::cflNumber, forceNumber and dtMax
    Stirring stirring = Stirring::CurrentAndWaves;
    Vec3 size{2.5f, 2.5f, 2.0f};  ///< tank interior in units of L (rounded to the lattice)
    Backend backend = Backend::Cpu;
};

/// The rock: which layer a point belongs to, and each layer's activation energy.
struct RockSpec {
    /// Layer index at a point given in units of L relative to `centre`, or -1 outside the rock.
    std::function<int(Vec3)> layerAt;
    std::vector<float> activation;  ///< E0 per layer (m^2/s, the unit of Eq. 3's E_s)
    Vec3 centre{};                  ///< in units of L; snapped to a fluid-lattice corner
    float radius = 1.0f;            ///< half-size of a box (units of L) holding the rock
};

/// When a run ends: once `stopFraction` of the rock volume has dissolved, or at `maxTime`.
struct RunLimits {
    double stopFraction = 0.95;
    double maxTime = 20.0;  ///< s
};

/// What one run measured: every rock particle's initial position, layer and dissolution time.
struct DissolutionRun {
    std::vector<Vec3> rockPos;        ///< initial positions (m)
    std::vector<int> rockLayer;
    std::vector<float> dissolvedAt;   ///< s, -1 for particles still solid at the end
    std::vector<double> sortedTimes;  ///< dissolution times of the dissolved ones, ascending
    float fluidSpacing = 0, soluteSpacing = 0;
    size_t fluidCount = 0, boundaryCount = 0;
    double endTime = 0;
    long steps = 0;
    float dtMin = 0, dtMax = 0, maxSpeed = 0;

    size_t RockCount() const { return rockPos.size(); }
    /// Rock volume at the start: count * soluteSpacing^3 (m^3).
    double Volume() const;
    /// Dissolved volume fraction at time t (particles dissolved at or before t).
    double FractionAt(double t) const;
    /// First time the dissolved fraction reaches f; NaN when the run ended before that.
    double TimeToFraction(double f) const;
    /// One line: particle counts, spacings, steps and time steps.
    std::string Describe() const;
};

/// A tank ready to dissolve: the water already moving around the rock.
struct TankScene {
    SimulationConfig config;
    HostParticles particles;  ///< rock first (creation order), then fluid, then walls
    size_t rockCount = 0, fluidCount = 0, boundaryCount = 0;
    double spinUpTime = 0;    ///< s of flow before dissolution was switched on
    long spinUpSteps = 0;
};

/// Samples the rock, the water and the walls, then runs the flow with dissolution off for one
/// wave period, so that the rock meets developed flow instead of the impulsive start (whose
/// impact would dissolve the first layer at a rate the stirred water never has again).
TankScene BuildTank(const TankSetup& tank, const RockSpec& rock);

/// Runs a built tank with dissolution on (deterministic: same input, same bits).
DissolutionRun DissolveTank(const TankScene& scene, const RunLimits& limits);

/// Largest |fraction_a(t) - fraction_b(t)| over the time both runs cover (the sampling metric of
/// the paper's Sec. 4.2, there 3.4 % of the sphere volume).
double MaxFractionDifference(const DissolutionRun& a, const DissolutionRun& b);

/// Dissolved fraction against time, `samples` rows of (t, fraction) from 0 to the run's end.
std::vector<std::vector<double>> FractionSeries(const DissolutionRun& run, int samples);

/// The rocks of the paper's Fig. 4, all of volume L^3, and a cylinder held out of fits.
enum class RockShape { Sphere, Cube, SpikyCube, Cylinder };

const char* RockShapeName(RockShape shape);
/// "sphere", "cube", "spiky" or "cylinder"; throws strata::UsageError otherwise.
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
    auto operator<=>(const ShapeCase&) const = default;
};

/// Runs a shape case until 95 % of the rock has dissolved. Runs are deterministic, so each case
/// is simulated once per process and remembered: scenes that share a case (the test binary runs
/// them all) share the run.
const DissolutionRun& SimulateShape(const ShapeCase& c);

/// Fraction of the rock volume whose dissolution defines the dissolution time T of Eq. 5-7.
/// Not 100 %: the last few particles sit in sheltered pockets (the wake, the corners against the
/// flow's turning point) and their times are single-particle noise; 95 % is the point where the
/// whole shape, not a leftover grain, has gone (dissolution testing's usual t95).
constexpr double kDissolvedFraction = 0.95;

}  // namespace strata

// Parameters of the weakly compressible SPH fluid, its boundary, and the driving forces.
#pragma once

#include "platform.h"
#include "sph_kernels.h"

namespace strata {

/// Axis-aligned box in local coordinates.
struct Box {
    Vec3 lo, hi;
    STRATA_HD bool Contains(Vec3 x) const {
        return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z &&
               x.z <= hi.z;
    }
};

/// Constant acceleration in a region: a current. The push stops once the local flow reaches
/// `targetSpeed` along the direction (a governor), so a current settles at a chosen speed
/// instead of accelerating without bound in a periodic channel.
struct CurrentForce {
    bool enabled = false;
    Box region{};
    Vec3 acceleration{};       ///< m/s^2
    float targetSpeed = 0.0f;  ///< m/s along acceleration; 0 = no governor
};

/// Waves as an oscillating horizontal acceleration a(t) = A sin(2 pi t / T) d in a region
/// (a shaking-tank wave maker: water sloshes with period T). With a quadrature direction q the
/// acceleration is A (sin(2 pi t / T) d + cos(2 pi t / T) q): for q a unit vector normal to d it
/// turns at constant magnitude in the plane of d and q (circular stirring, no preferred face).
struct WaveForce {
    bool enabled = false;
    Box region{};
    Vec3 direction{1, 0, 0};   ///< unit vector
    Vec3 quadrature{0, 0, 0};  ///< driven a quarter period ahead of `direction`; 0 = none
    float amplitude = 0.0f;    ///< m/s^2
    float period = 1.0f;       ///< s
};

/// An inflow/outflow pair that keeps a river running: fluid crossing the outflow plane along
/// `axis` re-enters at the inflow plane with the inflow velocity (mass is conserved).
struct RiverRecycle {
    bool enabled = false;
    int axis = 0;  ///< 0 = x, 1 = y
    float inflowPlane = 0.0f;
    float outflowPlane = 0.0f;
    Vec3 inflowVelocity{};
};

/// A river's open boundaries (water.fill = river): reserve particles enter at their emission
/// times; fluid within `drainBand` of the side faces or the floor, or over a column outside the
/// river's corridor (spilled over its banks into the unsampled terrain), leaves
/// (RiverExchangeAt). The corridor is a columnsX x columnsY grid of `columnSize` columns from
/// the domain's low corner (SimulationConfig::riverColumns: 0 outside, 1 inside, 2 + k in
/// inflow k's buffer, where water moves at the inflow's velocity); none = every column.
struct RiverOpenBoundary {
    bool enabled = false;
    float drainBand = 0.0f;  ///< m
    int columnsX = 0, columnsY = 0;
    float columnSize = 0.0f;  ///< m
};

struct DrivingForces {
    CurrentForce current;
    WaveForce waves;
    RiverRecycle river;
    RiverOpenBoundary openRiver;
};

/// How pressure keeps the water incompressible.
enum class PressureSolver {
    /// Weakly compressible: Tait equation of state (Becker & Teschner 2007), explicit; the time
    /// step follows the sound speed, dt <= C h / (c0 + vmax).
    Wcsph,
    /// Divergence-free SPH (Bender & Koschier 2015, 2017): an iterative density solve and a
    /// divergence solve every step; the time step follows the flow, dt <= C d / vmax.
    Dfsph,
};

/// The iteration limits of the DFSPH solves: iterate until the mean predicted compression
/// (density solve) or the mean compression over one step (divergence solve) is at most the
/// tolerance, at least `min` and at most `max` iterations.
struct DfsphTolerances {
    float density = 1e-3f;     ///< mean (rho* - rho0) / rho0
    float divergence = 1e-3f;  ///< mean dt (D rho / Dt) / rho0
    int minDensityIterations = 2;
    int minDivergenceIterations = 1;
    int maxIterations = 100;
};

/// SPH water: Monaghan's artificial viscosity, Akinci et al. 2012 boundary particles and one
/// of the two pressure solvers.
struct SphParams {
    PressureSolver solver = PressureSolver::Wcsph;
    DfsphTolerances dfsph;
    float spacing = 0.1f;         ///< fluid particle spacing d (m)
    float supportRadius = 0.2f;   ///< h = 2 d
    float restDensity = 1000.0f;  ///< rho0 (kg/m^3)
    float particleMass = 1.0f;    ///< rho0 d^3
    /// c0, >= 10 x the largest expected flow speed (WCSPH's stiffness; both solvers' artificial
    /// viscosity and runaway-speed limit)
    float soundSpeed = 20.0f;
    float gamma = 7.0f;  ///< Tait exponent
    /// p_b (Pa) added to the equation of state before the clamp at 0: the background pressure
    /// of a confined flow (Morris et al. 1997). A closed tank around dissolving rock must fill
    /// the rock's volume as it goes (8 % of the water in the stirred tank); without it the
    /// expanded water sits at p = 0 and leaves voids on the rock. 0 with a free surface.
    float backgroundPressure = 0.0f;
    /// Kinematic viscosity of the water, nu (m^2/s): the laminar term of Monaghan 2005, the same
    /// at every spacing, so a scene keeps its Reynolds number U L / nu when it is refined.
    float viscosity = 0.0f;
    /// Monaghan 1992 artificial viscosity alpha (fluid-fluid, approaching pairs only). It acts
    /// as nu_art = alpha h c0 / 10, which shrinks with the spacing: keep it to the small amount
    /// stability needs and give the water its viscosity through `viscosity`.
    float viscosityAlpha = 0.02f;
    /// nu_b (m^2/s): no-slip friction against the box walls (Morris et al. 1997). Rock is
    /// free-slip: its boundary layer is far thinner than a particle at any spacing a terrain
    /// affords, and a no-slip rock would resolve a numerical layer of thickness ~h whose
    /// near-wall speed, the one the dissolution sees, falls with the spacing.
    float wallViscosity = 0.0f;
    float WallViscosity() const { return wallViscosity; }
    /// The artificial viscosity as a kinematic viscosity (m^2/s), for the time-step limit.
    float ArtificialViscosity() const { return 0.1f * viscosityAlpha * supportRadius * soundSpeed; }
    Vec3 gravity{0.0f, 0.0f, -9.81f};
    Box domain{};  ///< particles are kept inside (box walls, safety clamp)
    bool periodicX = false, periodicY = false, periodicZ = false;
    float cflNumber = 0.4f;     ///< WCSPH: dt <= C h / (c0 + vmax); DFSPH: dt <= C d / vmax
    float forceNumber = 0.25f;  ///< dt <= C sqrt(h / amax)
    float dtMax = 5e-3f;
    float dtMin = 1e-7f;        ///< below this the run is declared unstable
    float runawaySpeed = 0.0f;  ///< |v| above this stops the run; 0 = 2 c0

    float Stiffness() const { return restDensity * soundSpeed * soundSpeed / gamma; }
};

/// Everything a step kernel needs, by value (POD, identical on host and device).
struct StepConstants {
    KernelConstants kernel;
    float rho0, mass, stiffness, gamma, c0, alpha;
    float backgroundPressure;  ///< p_b (Pa), added before the clamp at 0
    float viscosity;           ///< nu (m^2/s) of the water's laminar viscosity
    float wallViscosity;       ///< nu_b (m^2/s) of the no-slip wall friction term
    float boundaryVolume;      ///< volume of a wall particle, d^3 (walls use the fluid lattice)
    Vec3 gravity;
    Box domain;
    bool periodicX, periodicY, periodicZ;
    DrivingForces forces;
};

}  // namespace strata

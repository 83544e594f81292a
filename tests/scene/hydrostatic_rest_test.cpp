// Water started at its hydrostatic (Tait) density: CompressToHydrostaticRest moves each lattice
// column by the integral of 1 - rho0 / rho(z), and a still tank built so stays at rest, where
// the rest-density lattice at p = 0 falls onto the floor and rings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "cuda/simulation.h"
#include "src/scene/hydrostatic_start.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

/// int_{zBottom}^{z} (1 - rho0 / rho(z')) dz' with rho = rho0 (1 + p / B)^(1/gamma),
/// p = rho0 g (surface - z'), by the midpoint rule: independent of the closed form it checks.
double NumericalDisplacement(const SphParams& s, double surface, double zBottom, double z) {
    const int n = 20000;
    const double dz = (z - zBottom) / n, b = double(s.Stiffness());
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double zi = zBottom + (i + 0.5) * dz;
        const double p = double(s.restDensity) * -double(s.gravity.z) * std::max(0.0, surface - zi);
        sum += (1.0 - std::pow(1.0 + p / b, -1.0 / double(s.gamma))) * dz;
    }
    return sum;
}

TEST(HydrostaticRest, DisplacementIsTheIntegralOfTheTaitCompression) {
    // A tiny column under strong compression (c0 = 3 m/s, g = 12 m/s^2: p / B = 3.7 at its
    // floor) and a second one beside it, broken by a gap of three spacings (water under and over
    // a rock arch): each segment's own bottom stays in place.
    const float d = 0.05f;
    HostParticles p;
    AddLattice(p, Box{{0, 0, 0.1f}, {d, d, 0.1f + 8 * d}}, d, ParticleKind::Fluid);
    AddLattice(p, Box{{d, 0, 0.3f}, {2 * d, d, 0.3f + 4 * d}}, d, ParticleKind::Fluid);
    AddLattice(p, Box{{d, 0, 0.05f}, {2 * d, d, 0.05f + 2 * d}}, d, ParticleKind::Fluid);
    // A solid out of every fluid particle's reach (solids within it scale the squeeze: tested
    // below), to check that only fluid moves.
    AddLattice(p, Box{{0, 0, -4 * d}, {2 * d, d, -3 * d}}, d, ParticleKind::Boundary);
    const HostParticles before = p;
    SphParams s = MakeSphParams(d, 0.3f, Box{{0, 0, 0}, {1, 1, 1}});
    s.gravity = {0.0f, 0.0f, -12.0f};  // any magnitude along -z
    const float surface = 0.5f;
    CompressToHydrostaticRest(p, s, surface, d);
    for (size_t i = 0; i < p.size(); ++i) {
        const Vec4 a = before.pos[i], b = p.pos[i];
        EXPECT_EQ(a.x, b.x);
        EXPECT_EQ(a.y, b.y);
        if (KindOf(a) != int(ParticleKind::Fluid)) {
            EXPECT_EQ(a.z, b.z) << "only fluid moves";
            continue;
        }
        const double zBottom = a.x < d ? 0.1 : a.z < 0.2f ? 0.05 : 0.3;
        const double expected = NumericalDisplacement(s, surface, zBottom, a.z);
        EXPECT_NEAR(a.z - b.z, expected, 1e-6) << "particle " << i << " at z = " << a.z;
        EXPECT_GT(a.z - b.z, 0.0f) << "every particle above the bottom face moves down";
    }
    // The lowest particle of the long column, 0.375 m below the surface, moves by well over the
    // tolerance (so the check above has something to check).
    EXPECT_GT(before.pos[0].z - p.pos[0].z, 0.05f * d);
    // Without gravity nothing moves.
    HostParticles still = before;
    s.gravity = {0.0f, 0.0f, 0.0f};
    CompressToHydrostaticRest(still, s, surface, d);
    for (size_t i = 0; i < still.size(); ++i) EXPECT_EQ(still.pos[i].z, before.pos[i].z);
}

/// The largest bulk motion of a closed cube tank of water H deep (c0 = 10 sqrt(2 g H), the
/// default artificial viscosity) over `duration` s, started from the lattice as built or
/// compressed to hydrostatic rest: the rms fluid speed and the speed of the centre of mass.
struct TankMotion {
    double rmsSpeed = 0.0, centreOfMassSpeed = 0.0;
};

TankMotion MotionOfStillTank(float depth, int res, float duration, bool hydrostaticStart) {
    const float d = depth / float(res);
    const Box water{{0, 0, 0}, {depth, depth, depth}};
    const Box domain{{0, 0, 0}, {depth, depth, 2.0f * depth}};
    SimulationConfig c;
    c.sph = MakeSphParams(d, std::sqrt(2.0f * 9.81f * depth), domain);
    c.dissolution.enabled = false;
    HostParticles p;
    AddLattice(p, water, d, ParticleKind::Fluid);
    AddBoxWalls(p, domain, d, 2, WallFaces{});
    if (hydrostaticStart) CompressToHydrostaticRest(p, c.sph, depth, d);
    Simulation sim(c, p);
    TankMotion m;
    sim.AdvanceTo(duration, [&](const Simulation& s) {
        const HostParticles snap = s.Snapshot();
        double v2 = 0.0;
        Vec3 sum{0.0f, 0.0f, 0.0f};
        int n = 0;
        for (size_t i = 0; i < snap.size(); ++i) {
            if (KindOf(snap.pos[i]) != int(ParticleKind::Fluid)) continue;
            const Vec3 v = Xyz(snap.vel[i]);
            v2 += Norm2(v);
            sum += v;
            ++n;
        }
        m.rmsSpeed = std::max(m.rmsSpeed, std::sqrt(v2 / n));
        m.centreOfMassSpeed = std::max(m.centreOfMassSpeed, std::sqrt(Norm2(sum)) / double(n));
        return true;
    });
    return m;
}

/// The SPH density of the water in a rock shaft two particles wide (0.5 m deep under 0.2 m of
/// open water, rock at solute spacing ds), one step after a hydrostatic start, against the Tait
/// density of its lattice depth: the largest |rho / rho_target - 1| over the shaft's interior
/// (a kernel radius clear of its floor and mouth), in units of the hydrostatic compression
/// there. `countSolids` false gives the start that ignored the rock (compressed as open water).
double ShaftDensityError(float ds, bool countSolids) {
    const float d = 0.05f, g = 9.81f;
    const float top = 0.8f, rockTop = 0.6f, shaftFloor = 0.1f;
    const Box shaft{{0.2f, 0.2f, shaftFloor}, {0.3f, 0.3f, rockTop}};
    const Box domain{{0, 0, 0}, {0.5f, 0.5f, 1.2f}};
    SimulationConfig c;
    c.sph = MakeSphParams(d, std::sqrt(2.0f * g * (top - shaftFloor)), domain);
    c.dissolution.enabled = false;
    c.dissolution.soluteSpacing = ds;
    HostParticles p;
    AddLattice(p, Box{{0, 0, shaftFloor}, {0.5f, 0.5f, top}}, d, ParticleKind::Fluid, -1, 0.0f,
               [&](Vec3 x) { return x.z > rockTop || shaft.Contains(x); });
    const HostParticles lattice = p;
    if (!countSolids) CompressToHydrostaticRest(p, c.sph, top, ds);  // fluid alone: open water
    AddLattice(p, Box{{0, 0, 0}, {0.5f, 0.5f, rockTop}}, ds, ParticleKind::Solute, 0, 1e9f,
               [&](Vec3 x) { return !shaft.Contains(x); });
    AddBoxWalls(p, domain, d, 2, WallFaces{});
    if (countSolids) CompressToHydrostaticRest(p, c.sph, top, ds);
    Simulation sim(c, p);
    sim.Step();
    const HostParticles snap = sim.Snapshot();
    double worst = 0.0;
    for (size_t i = 0; i < lattice.size(); ++i) {
        const Vec4 x = lattice.pos[i];
        if (!shaft.Contains(Xyz(x)) || x.z < shaftFloor + 2 * d || x.z > rockTop - 2 * d) continue;
        const double pressure = c.sph.restDensity * g * (top - x.z);
        const double target =
            c.sph.restDensity * std::pow(1.0 + pressure / c.sph.Stiffness(), 1.0 / c.sph.gamma);
        const double compression = target / c.sph.restDensity - 1.0;
        worst = std::max(worst, std::fabs(snap.density[i] / target - 1.0) / compression);
    }
    return worst;
}

TEST(HydrostaticRest, WaterInARockShaftStartsAtItsWeight) {
    // Rock holds most of a shaft particle's kernel (share ~0.4) and does not move: squeezing
    // the water as open water raised its density by only that share of the compression, and
    // the column started light and bounced (the hard-terrain pit: 16 m/s jets out of a 1.6 m/s
    // slosh). Rock on the water's lattice (ds = d), where the rest sums are exact. (At rock
    // spacing d/2 the rock itself weighs 3 % too much at a face, whatever the start: see the
    // next test.)
    const float ds = 0.05f;
    const double open = ShaftDensityError(ds, false), counted = ShaftDensityError(ds, true);
    std::printf("density error / compression: open-water start %.3f, solids counted %.3f\n", open,
                counted);
    EXPECT_GT(open, 0.2) << "the open-water start is short of its weight";
    EXPECT_LT(counted, 0.02);
}

TEST(HydrostaticRest, FluidShareBesideAFlatFace) {
    // The first water layer, d/2 over a flat rock face (h = 2d): the water's half-lattice sums
    // to 0.8503 of the full lattice; rock on the same lattice adds the missing 0.1497 (share
    // 0.8503), rock at d/2 adds 0.1799 (share 0.8254: the finer rock tends to the kernel's
    // integral below the face, 0.188, and overweighs the water's lattice by 3 %).
    const float d = 0.05f;
    const SphParams s = MakeSphParams(d, 1.0f, Box{{0, 0, -1}, {1, 1, 1}});
    const double fluidHalf = 0.8503;
    for (auto [ds, rockSum] : {std::pair{d, 0.1497}, std::pair{d / 2, 0.1799}}) {
        HostParticles p;
        AddLattice(p, Box{{0, 0, 0}, {0.5f, 0.5f, 0.5f}}, d, ParticleKind::Fluid);
        AddLattice(p, Box{{0, 0, -0.2f}, {0.5f, 0.5f, 0}}, ds, ParticleKind::Solute, 0, 1.0f);
        const std::vector<float> share = FluidKernelShares(p, s, ds);
        int checked = 0;
        for (size_t i = 0; i < p.size(); ++i) {
            const Vec4 x = p.pos[i];
            if (KindOf(x) != int(ParticleKind::Fluid)) {
                EXPECT_EQ(share[i], 0.0f);
            } else if (x.z > 2 * d) {
                EXPECT_EQ(share[i], 1.0f) << "z " << x.z;  // no solid within h = 2d
            } else if (x.z < d && x.x > 2 * d && x.x < 0.5f - 2 * d && x.y > 2 * d &&
                       x.y < 0.5f - 2 * d) {
                EXPECT_NEAR(share[i], fluidHalf / (fluidHalf + rockSum), 2e-4) << "ds " << ds;
                ++checked;
            }
        }
        EXPECT_GT(checked, 0);
    }
}

TEST(HydrostaticRest, StillTankStaysAtRest) {
    // H = 0.3 m, L/d = 16, over the time 2H / c0 in which the rest-density lattice at p = 0
    // falls onto its own compression (the free-fall speed reached, g 2H / c0, is 0.24 m/s).
    // Measured: rms speed 0.079 m/s from the lattice, 0.021 from hydrostatic rest; centre of
    // mass 0.068 against 0.010 m/s. What is left is the free surface (the kernel's deficit
    // leaves its top layers at p = 0 under summation density) and the corners.
    const float depth = 0.3f, g = 9.81f;
    const float fall = 2.0f * depth / (10.0f * std::sqrt(2.0f * g * depth));
    const double freeFallSpeed = g * fall;
    const TankMotion lattice = MotionOfStillTank(depth, 16, fall, false);
    const TankMotion rest = MotionOfStillTank(depth, 16, fall, true);
    std::printf(
        "rms speed: lattice %g, hydrostatic %g m/s; centre of mass: lattice %g, "
        "hydrostatic %g m/s; g 2H/c0 = %g m/s\n",
        lattice.rmsSpeed, rest.rmsSpeed, lattice.centreOfMassSpeed, rest.centreOfMassSpeed,
        freeFallSpeed);
    EXPECT_GT(lattice.centreOfMassSpeed, 0.2 * freeFallSpeed) << "the old start does fall";
    EXPECT_LT(rest.centreOfMassSpeed, 0.05 * freeFallSpeed);
    EXPECT_LT(rest.centreOfMassSpeed, lattice.centreOfMassSpeed / 5.0);
    EXPECT_LT(rest.rmsSpeed, 0.15 * freeFallSpeed);
    EXPECT_LT(rest.rmsSpeed, lattice.rmsSpeed / 3.0);
}

}  // namespace
}  // namespace strata

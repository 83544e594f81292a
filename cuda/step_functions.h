// Per-particle work of one simulation step, written once for both compilers. Each function
// computes one particle's result from a gather over its neighbours (no scatter, no atomics), so
// the outcome does not depend on thread scheduling: same input, same bits.
#pragma once

#include "body_pose.h"
#include "dissolution_params.h"
#include "neighbour_grid.h"
#include "particles.h"
#include "sph_params.h"

namespace strata {

/// Calls f(j, kind_j, r_ij, |r_ij|^2) for every particle j within the support radius of
/// particle i, i itself included (dissolved ones are not neighbours), r_ij = x_i - x_j through
/// periodic images, in cell order (sums over it are ordered: the same bits every run).
template <class F>
STRATA_HD inline void ForEachInSupport(int i, const ParticleView& p, const GridView& g,
                                       const StepConstants& c, F&& f) {
    const Vec3 xi = Xyz(p.pos[i]);
    ForEachNeighbourCandidate(g, xi, [&](uint32_t j, Vec3 shift) {
        const Vec4 xj4 = p.pos[j];
        const int kj = KindOf(xj4);
        if (IsInactive(kj)) return;
        const Vec3 rij = xi - (Xyz(xj4) + shift);
        const float r2 = Norm2(rij);
        if (r2 >= c.kernel.h2) return;
        f(j, kj, rij, r2);
    });
}

/// ForEachInSupport without particle i: its neighbours only.
template <class F>
STRATA_HD inline void ForEachNeighbourInSupport(int i, const ParticleView& p, const GridView& g,
                                                const StepConstants& c, F&& f) {
    ForEachInSupport(i, p, g, c, [&](uint32_t j, int kj, Vec3 rij, float r2) {
        if (j != uint32_t(i)) f(j, kj, rij, r2);
    });
}

/// Keys for the per-step counting/radix sort: the cell, or the sentinel for dissolved ones.
STRATA_HD inline uint32_t SortKeyAt(int i, const ParticleView& p, const GridSpec& g) {
    const Vec4 x = p.pos[i];
    return IsInactive(KindOf(x)) ? g.SentinelKey() : g.KeyOf(Xyz(x));
}

/// Marks the start and end of every occupied cell in the sorted key array.
STRATA_HD inline void CellRangeAt(int i, int n, const uint32_t* keys, uint32_t sentinel,
                                  uint32_t* cellStart, uint32_t* cellEnd, int* activeCount) {
    const uint32_t k = keys[i];
    const bool first = (i == 0) || keys[i - 1] != k;
    const bool last = (i == n - 1) || keys[i + 1] != k;
    if (k == sentinel) {
        if (first) *activeCount = i;  // only one i satisfies this
        return;
    }
    if (first) cellStart[k] = uint32_t(i);
    if (last) {
        cellEnd[k] = uint32_t(i + 1);
        if (i == n - 1) *activeCount = n;
    }
}

/// Solid particles: the Akinci et al. 2012 boundary weight Psi_b = rho0 V_b (stored in rhoP.x),
/// and for rock the colour field of the rock itself, phi_s = (V/N) sum_{j in solute} W_sj (1
/// inside the rock, about 1/2 on a flat face: Eq. 2's volume-mass ratio) with |grad phi_s|.
/// Akinci's V_b = 1 / sum_k W_bk is meant for boundaries sampled only on their surface; strata
/// samples solids through (rock volumes, walls two layers deep, enough for the support h = 2d),
/// so the sum is taken over the complete lattice, giving V_b = d_b^3 (lattice sum 0.99997 / d^3
/// for this kernel). Summing over the truncated lattice would double the volume of every
/// surface particle and over-count the density of water next to walls (the hydrostatic
/// validation showed pressure errors above 10 %).
/// Under the `surface` model (`fading`) a rock particle's weight is its undissolved part,
/// Psi_s = rho0 V_s (1 - xi_s): see DissolveSurfaceAt.
STRATA_HD inline void SolidVolumeAt(int i, const ParticleView& p, const GridView& g,
                                    const StepConstants& c, float soluteCellVolume, bool fading) {
    const Vec4 xi4 = p.pos[i];
    const int kind = KindOf(xi4);
    if (!IsSolid(kind)) return;
    const bool solute = kind == int(ParticleKind::Solute);
    const float left = fading && solute ? 1.0f - fminf(p.energy[i], 1.0f) : 1.0f;
    p.rhoP[i] = {c.rho0 * (solute ? soluteCellVolume : c.boundaryVolume) * left, 0.0f};
    if (!solute) return;
    const Vec3 xi = Xyz(xi4);
    float sumSolute = 0.0f;
    Vec3 grad{0.0f, 0.0f, 0.0f};
    ForEachNeighbourCandidate(g, xi, [&](uint32_t j, Vec3 shift) {
        const Vec4 xj4 = p.pos[j];
        if (KindOf(xj4) != int(ParticleKind::Solute)) return;
        const Vec3 rij = xi - (Xyz(xj4) + shift);
        const float r2 = Norm2(rij);
        if (r2 >= c.kernel.h2) return;
        const float r = sqrtf(r2);
        sumSolute += CubicW(r, c.kernel);
        grad += CubicGradW(rij, r, c.kernel);
    });
    p.solidField[i] = {soluteCellVolume * sumSolute, soluteCellVolume * sqrtf(Norm2(grad))};
}

/// Fluid density rho_i = sum_j m W_ij + sum_b Psi_b W_ib, Tait pressure
/// p = B ((rho/rho0)^gamma - 1) + p_b clamped at 0 (no tensile pull at the free surface).
STRATA_HD inline void DensityAt(int i, const ParticleView& p, const GridView& g,
                                const StepConstants& c) {
    const Vec4 xi4 = p.pos[i];
    if (KindOf(xi4) != int(ParticleKind::Fluid)) return;
    const Vec3 xi = Xyz(xi4);
    float rhoFluid = 0.0f, rhoSolid = 0.0f;
    ForEachNeighbourCandidate(g, xi, [&](uint32_t j, Vec3 shift) {
        const Vec4 xj4 = p.pos[j];
        const float r2 = Norm2(xi - (Xyz(xj4) + shift));
        if (r2 >= c.kernel.h2) return;
        const int kj = KindOf(xj4);
        const float w = CubicW(sqrtf(r2), c.kernel);
        if (kj == int(ParticleKind::Fluid)) {
            rhoFluid += w;
        } else if (IsSolid(kj)) {
            rhoSolid += p.rhoP[j].x * w;
        }
    });
    const float rho = c.mass * rhoFluid + rhoSolid;
    const float ratio = rho / c.rho0;
    float pressure = c.stiffness * (powf(ratio, c.gamma) - 1.0f) + c.backgroundPressure;
    pressure = pressure > 0.0f ? pressure : 0.0f;
    p.rhoP[i] = {rho, pressure / (rho * rho)};
}

/// p_f / rho_f^2 + p_b / rho_f^2 for fluid f next to boundary particle b, r_fb = x_f - x_b.
/// Static solids mirror the fluid's pressure, p_b = p_f (the term doubled: see AccelerationAt).
/// Rigid bodies' particles (rhoP.y = 1, cuda/body_coupling.h) extrapolate it hydrostatically,
/// p_b = max(p_f + rho_f g . (x_b - x_f), 0) (Adami et al. 2012 Eq. 27 for a body at rest): with
/// p_b = p_f the pressure across a face is the first water layer's, d/2 out, and a body of
/// height L feels the lift of L + d. For static solids (rhoP.y = 0) the sum is 2 p_f / rho_f^2,
/// the term as it was, to the bit.
STRATA_HD inline float MirroredPressureSum(Vec2 rpf, float extrapolate, Vec3 rfb,
                                           const StepConstants& c) {
    if (extrapolate == 0.0f) return rpf.y + rpf.y;  // static solids: no extra work
    const float pb = rpf.y - Dot(c.gravity, rfb) / rpf.x;
    return rpf.y + (pb > 0.0f ? pb : 0.0f);
}

/// Akinci et al. 2012 Eq. 11-12's viscosity between fluid f and a rigid body's particle b,
/// Pi_fb = -nu min(v_fb . r_fb, 0) / (r^2 + eta^2), nu = 2 alpha h c0 / (rho_f + rho_b) with
/// rho_b = rho_f (Monaghan 1992's, as between water particles; a_f += -Psi_b Pi_fb gradW): a
/// moving body's only friction with the water (rock is free-slip), and what damps the coupling.
/// 0 for static solids (isBody = 0) and receding pairs.
STRATA_HD inline float BodyViscosityPi(float isBody, float rhoF, float vr, float r2, float eta2,
                                       const StepConstants& c) {
    if (isBody == 0.0f || vr >= 0.0f) return 0.0f;
    const float nu = c.alpha * c.kernel.h * c.c0 / rhoF;
    return -nu * vr / (r2 + eta2);
}

/// External acceleration from the scene's driving forces at x and time t.
STRATA_HD inline Vec3 DrivingAcceleration(Vec3 x, Vec3 v, float t, const DrivingForces& f) {
    Vec3 a{0.0f, 0.0f, 0.0f};
    if (f.current.enabled && f.current.region.Contains(x)) {
        const CurrentForce& cur = f.current;
        const Vec3 push = cur.acceleration;
        bool on = true;
        if (cur.targetSpeed > 0.0f) {
            const float amag = sqrtf(Norm2(push));
            on = amag > 0.0f && Dot(v, push) / amag < cur.targetSpeed;
        }
        if (on) a += push;
    }
    if (f.waves.enabled && f.waves.region.Contains(x)) {
        const float phase = 6.28318530718f * t / f.waves.period;
        a += (f.waves.amplitude * sinf(phase)) * f.waves.direction;
        if (Norm2(f.waves.quadrature) > 0.0f)
            a += (f.waves.amplitude * cosf(phase)) * f.waves.quadrature;
    }
    return a;
}

/// Fluid acceleration: symmetric pressure gradient; the water's laminar viscosity nu
/// (Monaghan 2005, a_i += 2 (d + 2) nu sum_j V_j (v_ij . r_ij) / (r^2 + eta^2) gradW_ij, d = 3,
/// with V_j = 2 m / (rho_i + rho_j)); Monaghan 1992 artificial viscosity on approaching pairs;
/// boundary pressure with mirroring (p_b = p_i, rho_b = rho_i: the term Akinci 2012 Eq. 10
/// gives, doubled so that a uniform pressure next to a wall exerts no net force, as it does
/// inside the fluid); no-slip friction against the box walls only (rock is free-slip, see
/// SphParams::wallViscosity); gravity and driving forces. Without `withPressure` (DFSPH, whose
/// solves apply pressure to the velocities) only the non-pressure terms. Also stores |v|^2 and
/// |a|^2 for the adaptive time step (non-finite values become +inf so the host sees them).
STRATA_HD inline void AccelerationAt(int i, const ParticleView& p, const GridView& g,
                                     const StepConstants& c, float t, bool withPressure,
                                     Vec2* stats) {
    const Vec4 xi4 = p.pos[i];
    if (KindOf(xi4) != int(ParticleKind::Fluid)) {
        stats[i] = {0.0f, 0.0f};
        return;
    }
    const Vec3 xi = Xyz(xi4);
    const Vec3 vi = Xyz(p.vel[i]);
    const Vec2 rpi = p.rhoP[i];
    const float h = c.kernel.h;
    const float eta2 = 0.01f * h * h;
    Vec3 a = c.gravity + DrivingAcceleration(xi, vi, t, c.forces);
    ForEachNeighbourInSupport(i, p, g, c, [&](uint32_t j, int kj, Vec3 rij, float r2) {
        const float r = sqrtf(r2);
        const Vec3 gradW = CubicGradW(rij, r, c.kernel);
        const Vec3 vij = vi - Xyz(p.vel[j]);
        const float vr = Dot(vij, rij);
        const Vec2 rpj = p.rhoP[j];
        if (kj == int(ParticleKind::Fluid)) {
            float coef = withPressure ? c.mass * (rpi.y + rpj.y) : 0.0f;
            const float rhoSum = rpi.x + rpj.x;
            // Laminar viscosity (the sign makes it a friction: -coef gradW opposes v_ij).
            coef -= 10.0f * c.viscosity * (2.0f * c.mass / rhoSum) * vr / (r2 + eta2);
            if (vr < 0.0f) {  // approaching: Monaghan 1992 Pi_ij
                const float nu = 2.0f * c.alpha * h * c.c0 / rhoSum;
                coef += c.mass * (-nu * vr / (r2 + eta2));
            }
            a += (-coef) * gradW;
        } else {
            const float psi = rpj.x;
            if (withPressure) a += (-psi * MirroredPressureSum(rpi, rpj.y, rij, c)) * gradW;
            if (rpj.y != 0.0f) a += (-psi * BodyViscosityPi(rpj.y, rpi.x, vr, r2, eta2, c)) * gradW;
            if (kj == int(ParticleKind::Boundary)) {
                // Wall friction: the Morris et al. 1997 laminar form, nu_b 2 sum_b V_b v_ib
                // (r . gradW) / (r^2 + eta^2), on the full relative velocity (no-slip walls).
                const float lap =
                    2.0f * c.wallViscosity * (psi / rpi.x) * Dot(rij, gradW) / (r2 + eta2);
                a += lap * vij;
            }
        }
    });
    p.acc[i] = MakeVec4(a, 0.0f);
    float v2 = Norm2(vi), a2 = Norm2(a);
    if (!(v2 <= 3e38f)) v2 = 3.4e38f * 10.0f;  // NaN or inf -> +inf
    if (!(a2 <= 3e38f)) a2 = 3.4e38f * 10.0f;
    stats[i] = {v2, a2};
}

/// The velocity half of semi-implicit Euler: v += dt a (fluid only).
STRATA_HD inline void KickAt(int i, const ParticleView& p, float dt) {
    if (KindOf(p.pos[i]) != int(ParticleKind::Fluid)) return;
    p.vel[i] = MakeVec4(Xyz(p.vel[i]) + dt * Xyz(p.acc[i]), 0.0f);
}

/// The position half: x += dt v for fluid particles, then the river's outflow-to-inflow
/// recycling, periodic wrapping and the domain's safety clamp. Water that would leave the domain
/// is kept on its face (its outward velocity removed) and counted in `*clamped`: nothing is
/// lost silently, and the run reports how much water pressed against an open face.
STRATA_HD inline void DriftAt(int i, const ParticleView& p, const StepConstants& c, float dt,
                              int* clamped) {
    Vec4 x4 = p.pos[i];
    if (KindOf(x4) != int(ParticleKind::Fluid)) return;
    Vec3 v = Xyz(p.vel[i]);
    Vec3 x = Xyz(x4) + dt * v;
    const RiverRecycle& river = c.forces.river;
    if (river.enabled) {
        float& coord = river.axis == 0 ? x.x : x.y;
        if (coord > river.outflowPlane) {
            coord -= river.outflowPlane - river.inflowPlane;
            v = river.inflowVelocity;
        }
    }
    const Box& d = c.domain;
    bool outside = false;
    auto keepInside = [&outside](float& xc, float& vc, float lo, float hi, bool periodic) {
        if (periodic) {
            const float len = hi - lo;
            if (xc < lo) xc += len;
            if (xc >= hi) xc -= len;
            return;
        }
        if (xc < lo) {
            xc = lo;
            vc = vc < 0.0f ? 0.0f : vc;
            outside = true;
        }
        if (xc > hi) {
            xc = hi;
            vc = vc > 0.0f ? 0.0f : vc;
            outside = true;
        }
    };
    keepInside(x.x, v.x, d.lo.x, d.hi.x, c.periodicX);
    keepInside(x.y, v.y, d.lo.y, d.hi.y, c.periodicY);
    keepInside(x.z, v.z, d.lo.z, d.hi.z, c.periodicZ);
    if (outside) AtomicIncrement(clamped);
    p.pos[i] = MakeVec4(x, x4.w);
    p.vel[i] = MakeVec4(v, 0.0f);
}

/// A river's open boundaries, after the step that ends at time t: reserve water whose emission
/// time has come becomes fluid at its inflow (position and velocity set by the scene), and
/// fluid within `drainBand` of the domain's side faces or floor (where the channel leaves the
/// raster) or over a column outside the corridor (`corridor`, null = none: water spilled over
/// the banks into terrain that has no particles, which would fall through it) is drained: kind
/// Drained, dissolvedAt = t. Each thread changes only its own particle, so the counts of
/// emitted and drained water, taken from the kinds, are the same in any thread order.
STRATA_HD inline void RiverExchangeAt(int i, const ParticleView& p, const StepConstants& c, float t,
                                      const uint8_t* corridor, const Vec4* inflowVelocity) {
    const Vec4 x4 = p.pos[i];
    const int kind = KindOf(x4);
    if (kind == int(ParticleKind::Reserve)) {
        if (p.dissolvedAt[i] > t) return;
        p.pos[i].w = float(int(ParticleKind::Fluid));
        p.dissolvedAt[i] = -1.0f;
        return;
    }
    if (kind != int(ParticleKind::Fluid)) return;
    const Box& d = c.domain;
    const RiverOpenBoundary& r = c.forces.openRiver;
    const float band = r.drainBand;
    bool out = x4.x < d.lo.x + band || x4.x > d.hi.x - band || x4.y < d.lo.y + band ||
               x4.y > d.hi.y - band || x4.z < d.lo.z + band;
    if (corridor && r.columnsX > 0 && r.columnsY > 0) {
        int ci = int(floorf((x4.x - d.lo.x) / r.columnSize));
        int cj = int(floorf((x4.y - d.lo.y) / r.columnSize));
        ci = ci < 0 ? 0 : (ci >= r.columnsX ? r.columnsX - 1 : ci);
        cj = cj < 0 ? 0 : (cj >= r.columnsY ? r.columnsY - 1 : cj);
        const int code = corridor[size_t(cj) * size_t(r.columnsX) + size_t(ci)];
        out = out || code == 0;
        // The inflow's buffer moves at the inflow's velocity (a velocity inlet), so the slot
        // the next layer enters is clear of the one before, whatever the water downstream does.
        if (!out && code >= 2 && inflowVelocity) p.vel[i] = inflowVelocity[code - 2];
    }
    if (!out) return;
    p.pos[i].w = float(int(ParticleKind::Drained));
    p.dissolvedAt[i] = t;
}

/// WCSPH's semi-implicit Euler step: the kick, then the drift.
STRATA_HD inline void IntegrateAt(int i, const ParticleView& p, const StepConstants& c, float dt,
                                  int* clamped) {
    KickAt(i, p, dt);
    DriftAt(i, p, c, dt, clamped);
}

/// A rock particle whose dissolution step finished it records the time (dissolvedAt, -1 while
/// solid) and stays rock until RemoveDissolvedAt, a pass of its own: changing its kind here,
/// while other threads read it as a neighbour candidate, would be a data race (found by
/// ThreadSanitizer; harmless to the result only because those readers skip all but water).
STRATA_HD inline void MarkDissolved(int i, const ParticleView& p, float t) { p.dissolvedAt[i] = t; }

/// A particle marked dissolved stops being rock (kind Dissolved, sorted out of the neighbour
/// grid), so its volume is open space the water flows into from the next step on; its mass
/// leaves the simulation (no sediment transport, as in the paper). Its position, layer and
/// dissolvedAt stay in the arrays as the record masks and statistics are made from.
STRATA_HD inline void RemoveDissolvedAt(int i, const ParticleView& p, int* dissolvedCount) {
    if (KindOf(p.pos[i]) != int(ParticleKind::Solute) || p.dissolvedAt[i] < 0.0f) return;
    p.pos[i].w = float(int(ParticleKind::Dissolved));
    AtomicIncrement(dissolvedCount);  // an integer count: the same in any thread order
}

/// The velocity of solid particle i's material: a rigid body's particle (marked rhoP.y = 1,
/// cuda/body_coupling.h) holds its body's v + omega x r; rock of no body is static, 0. The
/// `surface` model measures the water against it; `paper` against a non-rotating body's too
/// (then v + omega x r is v), and splits a rotating one's as the paper does (DissolvePaperAt).
/// v_f - 0 is v_f to the bit, so a scene without bodies computes exactly what it did without
/// them.
STRATA_HD inline Vec3 SolidVelocityAt(int i, const ParticleView& p) {
    return p.rhoP[i].y != 0.0f ? Xyz(p.vel[i]) : Vec3{0.0f, 0.0f, 0.0f};
}

/// `paper` (Eq. 3-4): a solute particle's excitation grows at
///   dE/dt = 1/2 phi_s sum_f V_f (|v_l x_sf + v_w| + eps)^2 W_poly6(x_s - x_f),
///   v_l = max((v_f - v_s) . x_sf, 0),  x_sf = (x_s - x_f) / |x_s - x_f|  (a velocity),
/// and the particle leaves the solid once E >= E0. The paper's split of a rigid body's motion
/// (Sec. 3.2): v_s is its linear velocity ("the relative linear velocity" of Eq. 4; 0 for rock
/// of no body), and v_w = w x r, r from the particle to the body's centre, is Eq. 3's angular
/// term, added to v_l's vector before squaring, only while the body rotates (w != 0). Where the
/// rock turns into the water (a leading face) v_w points into the rock, along v_l; where it
/// turns away (a trailing face) out of it, against the water that follows the face in: leading
/// faces are struck harder however the water near them moves. Without rotation the sum is
/// (v_l + eps)^2, the terms as they were, to the bit.
STRATA_HD inline void DissolvePaperAt(int i, const ParticleView& p, const GridView& g,
                                      const StepConstants& c, const DissolutionParams& d,
                                      const SolidBodies& bodies, float dt, float t) {
    const Vec3 xs = Xyz(p.pos[i]);
    const Vec3 vs = SolidVelocityAt(i, p);
    const int body = bodies.body ? bodies.body[i] : -1;
    Vec3 vLinear = vs, vw{0.0f, 0.0f, 0.0f};
    bool rotating = false;
    if (body >= 0) {
        const BodyPose q = bodies.poses[body];
        rotating = Norm2(q.angularVelocity) > 0.0f;
        if (rotating) {
            vLinear = q.velocity;
            vw = Cross(q.angularVelocity, q.centre - xs);
        }
    }
    float sum = 0.0f;
    ForEachNeighbourCandidate(g, xs, [&](uint32_t j, Vec3 shift) {
        const Vec4 xf4 = p.pos[j];
        if (KindOf(xf4) != int(ParticleKind::Fluid)) return;
        const Vec3 rsf = xs - (Xyz(xf4) + shift);
        const float r2 = Norm2(rsf);
        if (r2 >= c.kernel.h2 || r2 <= 0.0f) return;
        const float r = sqrtf(r2);
        const float vn = Dot(Xyz(p.vel[j]) - vLinear, rsf) / r;
        const float vl = vn > 0.0f ? vn : 0.0f;
        const float s = (rotating ? sqrtf(Norm2((vl / r) * rsf + vw)) : vl) + d.epsilon;
        sum += (c.mass / p.rhoP[j].x) * s * s * Poly6W(r2, c.kernel);
    });
    if (sum <= 0.0f) return;
    const float e = p.energy[i] + dt * 0.5f * p.solidField[i].x * sum;
    p.energy[i] = e;
    if (e >= p.activation[i]) MarkDissolved(i, p, t + dt);
}

/// The water of each neighbour-grid cell, summed once per step for the face filter's far
/// cells: flow = (sum V_f v_f, sum V_f), moment = (sum V_f x_f, 0) over the cell's fluid
/// particles (both null without a face filter wider than the kernel).
struct CellFlowView {
    Vec4* flow;
    Vec4* moment;
};

STRATA_HD inline void CellFlowAt(int key, const ParticleView& p, const GridView& g,
                                 const StepConstants& c, const CellFlowView& cells) {
    float volume = 0.0f;
    Vec3 momentum{0.0f, 0.0f, 0.0f}, first{0.0f, 0.0f, 0.0f};
    const uint32_t b = g.cellStart[key];
    if (b != kEmptyCell)
        for (uint32_t j = b; j < g.cellEnd[key]; ++j) {
            if (KindOf(p.pos[j]) != int(ParticleKind::Fluid)) continue;
            const float v = c.mass / p.rhoP[j].x;
            volume += v;
            momentum += v * Xyz(p.vel[j]);
            first += v * Xyz(p.pos[j]);
        }
    cells.flow[key] = {momentum.x, momentum.y, momentum.z, volume};
    cells.moment[key] = {first.x, first.y, first.z, 0.0f};
}

/// The face filter's far cells: every cell beyond the 27 around x and within R of it counts
/// its water whole at its centroid (CellFlowAt), W_R varying little across a cell that far
/// out, added to the filter's sums `weight` (sum V_f W_R) and `flux` (sum V_f W_R v_f): one
/// read per cell, not per particle (the filter reaches ceil(R / h) cells each way: 729 cells
/// at R = 4 h). DissolveSurfaceAt sums the 27 near cells particle by particle.
STRATA_HD inline void AddFarCellFlow(Vec3 xs, const GridView& g, const KernelConstants& filter,
                                     const CellFlowView& cells, float& weight, Vec3& flux) {
    const Vec3 cell = g.spec.cellSize;
    const float edge = fminf(cell.x, fminf(cell.y, cell.z));
    const int reach = int(ceilf(filter.h / edge));
    ForEachCellWithin(g, xs, reach, [&](uint32_t key, Vec3 shift, int dx, int dy, int dz) {
        if (dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1 && dz >= -1 && dz <= 1) return;  // near
        const Vec4 f = cells.flow[key];
        if (f.w <= 0.0f) return;
        const Vec4 m = cells.moment[key];
        const Vec3 centroid = (1.0f / f.w) * Vec3{m.x, m.y, m.z} + shift;
        const float r2 = Norm2(xs - centroid);
        if (r2 >= filter.h2) return;
        const float w = CubicW(sqrtf(r2), filter);
        weight += w * f.w;
        flux += w * Vec3{f.x, f.y, f.z};
    });
}

/// `surface` (DissolutionModel::Surface): the dissolved fraction grows at
///   dxi/dt = 2 a_s Z exp(-E0 / (1/2 |u_f|^2 + 1/2 eps^2)),
///   a_s = max(|grad phi_s|, 2 (1 - phi_s) / h) * min(1, 8 c_f / (1 - phi_s)),
/// with u_f = sum_f V_f W v_f / c_f - v_s the filtered water velocity at the particle relative
/// to the rock's (v_s: SolidVelocityAt, 0 for rock of no body; filtering before squaring keeps
/// the particles' zero-mean noise out of e) and
/// c_f = sum_f V_f W the water's colour field there. With a face filter wider than the kernel
/// (DissolutionParams::faceFilter) u_f is the water's mean velocity over that radius instead: e
/// then measures the flow at a fixed distance from the rock, not the layer within 2 d of it
/// whose speed changes with the fluid and solute lattices.
/// - The area comes from the rock's own colour field phi: by the coarea formula the rock side
///   of a face holds half the integral of |grad phi| across it, so sum_s V_s 2 |grad phi_s| is
///   the rock's surface area (a lattice face: 1.02 / 1.00 / 1.00 of it at solute spacing d, d/2,
///   d/4 with h = 2d). phi is the solid's alone: where the water stands off the rock by a
///   little more or less (it does, by a few percent of d, as the solute is refined: the rock's
///   kernel sum meets the water's at another quadrature) the area does not change.
/// - The floor 2 (1 - phi) / h stands in where rock on opposite sides cancels grad phi (a
///   grain or a fin one particle thin, which would otherwise never go); on a face it stays
///   below |grad phi| at every depth.
/// - The particle's boundary weight fades with it, Psi_s = rho0 V_s (1 - xi): the water moves
///   into the rock's volume as it dissolves instead of meeting a whole empty cell at once (in
///   the closed tank that void drew jets of 2-3 m/s in a 0.5 m/s flow at a cell's removal).
/// - The wetting factor counts only the surface water reaches: water filling an eighth of the
///   particle's open neighbourhood (c_f >= (1 - phi) / 8) counts it whole, dry rock not at all.
///   It saturates that early because the water's own lattice fills the kernel unevenly near a
///   face: computed on a lattice face, saturating at a half (factor 2) loses 3 % of the area at
///   solute spacing d/2 and 10 % once the water stands off by 0.1 d; at an eighth 1 % and 3 %.
STRATA_HD inline void DissolveSurfaceAt(int i, const ParticleView& p, const GridView& g,
                                        const StepConstants& c, const DissolutionParams& d,
                                        const CellFlowView& cells, float dt, float t) {
    const Vec3 xs = Xyz(p.pos[i]);
    // One pass over the 27 cells gives the colour (SPH kernel) and the velocity sums, over the
    // face filter's kernel where it is wider (its further cells follow from their sums).
    const bool wide = d.faceFilter.h > c.kernel.h;
    const KernelConstants& velocityKernel = wide ? d.faceFilter : c.kernel;
    float colour = 0.0f, weight = 0.0f;
    Vec3 flux{0.0f, 0.0f, 0.0f};
    ForEachNeighbourCandidate(g, xs, [&](uint32_t j, Vec3 shift) {
        const Vec4 xf4 = p.pos[j];
        if (KindOf(xf4) != int(ParticleKind::Fluid)) return;
        const float r2 = Norm2(xs - (Xyz(xf4) + shift));
        if (r2 >= velocityKernel.h2) return;
        const float volume = c.mass / p.rhoP[j].x;
        const float r = sqrtf(r2);
        const float w = volume * CubicW(r, velocityKernel);
        weight += w;
        flux += w * Xyz(p.vel[j]);
        if (r2 < c.kernel.h2) colour += wide ? volume * CubicW(r, c.kernel) : w;
    });
    if (colour <= 0.0f) return;
    const Vec2 phi = p.solidField[i];
    const float open = 1.0f - phi.x > 1e-3f ? 1.0f - phi.x : 1e-3f;
    const float floorArea = 2.0f * open * c.kernel.invH;
    const float wetting = 8.0f * colour / open < 1.0f ? 8.0f * colour / open : 1.0f;
    const float area = (phi.y > floorArea ? phi.y : floorArea) * wetting;
    if (wide) AddFarCellFlow(xs, g, d.faceFilter, cells, weight, flux);
    const Vec3 u = (1.0f / weight) * flux - SolidVelocityAt(i, p);
    const float e = 0.5f * (Norm2(u) + d.epsilon * d.epsilon);
    const float rate = 2.0f * area * d.rate * expf(-p.activation[i] / e);
    const float xi = p.energy[i] + dt * rate;
    p.energy[i] = xi;
    const float cell = d.soluteSpacing * d.soluteSpacing * d.soluteSpacing;
    p.rhoP[i].x = c.rho0 * cell * (xi < 1.0f ? 1.0f - xi : 0.0f);
    if (xi >= 1.0f) MarkDissolved(i, p, t + dt);
}

/// The volume of rock a solute particle still holds (m^3): all of it under `paper`, the
/// undissolved fraction (1 - xi) under `surface`; 0 for everything else.
STRATA_HD inline double SoluteVolumeAt(int i, const ParticleView& p, const DissolutionParams& d,
                                       float soluteCellVolume) {
    if (KindOf(p.pos[i]) != int(ParticleKind::Solute)) return 0.0;
    if (d.model == DissolutionModel::Paper) return double(soluteCellVolume);
    const float left = 1.0f - p.energy[i];
    return double(soluteCellVolume) * double(left > 0.0f ? left : 0.0f);
}

/// One solute particle's dissolution step under the configured model.
STRATA_HD inline void DissolveAt(int i, const ParticleView& p, const GridView& g,
                                 const StepConstants& c, const DissolutionParams& d,
                                 const CellFlowView& cells, const SolidBodies& bodies, float dt,
                                 float t) {
    if (KindOf(p.pos[i]) != int(ParticleKind::Solute)) return;
    if (d.model == DissolutionModel::Paper)
        DissolvePaperAt(i, p, g, c, d, bodies, dt, t);
    else
        DissolveSurfaceAt(i, p, g, c, d, cells, dt, t);
}

}  // namespace strata

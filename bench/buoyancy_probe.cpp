// strata_buoyancy_probe: a box body HELD still in the buoyancy validation's tank (1 x 1 m, 0.5 m
// of water, MakeBodyTankScene); measures the water's force on it against rho0 g V_sub. Not a
// test: a diagnostic of the coupling's lift (issue 16). Averages over every step of the window
// (single steps' pressures alternate, as the hydrostatic validation found):
// - lift: the body's vertical load (BodyLoads, the engine's own sum), against rho0 g V_sub with
//   V_sub below the water's mass-coordinate level (its lattice volume, Tait-compressed);
// - the far water's hydrostatic level, from its mean pressures: p = rho0 g (H - z);
// - the lift by part (bottom layer, sides, top layer: host recompute of the engine's formula),
//   and the same pairs under exact hydrostatics p_f = rho0 g (H - z_f) (geometry or pressure?);
// - the mean pressure by layer against rho0 g (H - z): far water, under and over the body.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "cuda/body_coupling.h"
#include "cuda/simulation.h"
#include "cuda/sph_kernels.h"
#include "src/validation/body_tank_scene.h"

using namespace strata;

namespace {

constexpr double kG = 9.81;

/// The lift of body `ids` from snapshot `s`, by part (0 bottom layer, 1 sides, 2 top layer): the
/// engine's formula (Akinci 2012 Eq. 10, p_b from MirroredPressureSum) recomputed in double. With
/// `exact`, every fluid pressure is rho0 g (level - z) instead and rho_f = rho0.
void PartForces(const HostParticles& s, const BodyTankScene& sc, const std::vector<uint32_t>& ids,
                bool exact, double level, double out[3]) {
    const SphParams& sph = sc.config.sph;
    const KernelConstants k = MakeKernelConstants(sph.supportRadius);
    const double d = sc.spacing, rho0 = sph.restDensity, m = sph.particleMass;
    const double psi = rho0 * d * d * d;
    const float h = sph.supportRadius;
    double zmin = 1e30, zmax = -1e30;
    Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (uint32_t id : ids) {
        const Vec3 x = Xyz(s.pos[id]);
        zmin = std::min(zmin, double(x.z)), zmax = std::max(zmax, double(x.z));
        lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
        hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    }
    for (size_t f = 0; f < s.size(); ++f) {
        if (KindOf(s.pos[f]) != int(ParticleKind::Fluid)) continue;
        const Vec3 xf = Xyz(s.pos[f]);
        if (xf.x < lo.x - h || xf.x > hi.x + h || xf.y < lo.y - h || xf.y > hi.y + h ||
            xf.z < lo.z - h || xf.z > hi.z + h)
            continue;
        double rho = s.density[f], p = s.pressure[f];
        if (exact) rho = rho0, p = std::max(rho0 * kG * (level - xf.z), 0.0);
        for (uint32_t id : ids) {
            const Vec3 r = xf - Xyz(s.pos[id]);
            const float r2 = Norm2(r);
            if (r2 >= k.h2) continue;
            const Vec3 gw = CubicGradW(r, std::sqrt(r2), k);
            // F_b = m Psi (p_f + p_b) / rho_f^2 gradW(x_f - x_b), p_b = max(p_f - rho_f g z_bf, 0)
            const double pb = std::max(p - rho * kG * (double(s.pos[id].z) - xf.z), 0.0);
            const double fz = m * psi * (p + pb) / (rho * rho) * gw.z;
            const double z = s.pos[id].z;
            out[z < zmin + 0.5 * d ? 0 : (z > zmax - 0.5 * d ? 2 : 1)] += fz;
        }
    }
}

/// The water missing next to each face of box `b` (m^3): the volume of a slab `w` thick outside
/// the face less the volume m / rho_i of the fluid particles whose centres lie in it (0 for a
/// lattice continuing up to the face, d/2 beyond the body's particles). Faces: 0 bottom, 1 top,
/// 2 the four sides (their slabs over the body's height only).
void Depletion(const HostParticles& s, const Box& b, double w, double mass, double out[3]) {
    const double ax = double(b.hi.x - b.lo.x), ay = double(b.hi.y - b.lo.y);
    const double az = double(b.hi.z - b.lo.z);
    double vol[3] = {ax * ay * w, ax * ay * w, 2.0 * (ax + ay) * az * w};
    for (size_t i = 0; i < s.size(); ++i) {
        if (KindOf(s.pos[i]) != int(ParticleKind::Fluid)) continue;
        const Vec4 x = s.pos[i];
        const double v = mass / double(s.density[i]);
        const bool inX = x.x > b.lo.x && x.x<b.hi.x, inY = x.y> b.lo.y && x.y < b.hi.y;
        const bool inZ = x.z > b.lo.z && x.z < b.hi.z;
        if (inX && inY && x.z <= b.lo.z && x.z > b.lo.z - w) vol[0] -= v;
        if (inX && inY && x.z >= b.hi.z && x.z < b.hi.z + w) vol[1] -= v;
        const bool sideX =
            inY && inZ &&
            ((x.x <= b.lo.x && x.x > b.lo.x - w) || (x.x >= b.hi.x && x.x < b.hi.x + w));
        const bool sideY =
            inX && inZ &&
            ((x.y <= b.lo.y && x.y > b.lo.y - w) || (x.y >= b.hi.y && x.y < b.hi.y + w));
        if (sideX || sideY) vol[2] -= v;
    }
    for (int k = 0; k < 3; ++k) out[k] += vol[k];
}

/// The volume the water leaves to box `b` (m^3): the box grown by `w` on every side less the
/// volume m / rho_i of the fluid particles whose centres lie in it (the box itself, its faces,
/// edges and corners). At rest the lift is rho0 g times this (the water it displaces).
double Excluded(const HostParticles& s, const Box& b, double w, double mass) {
    double vol = double(b.hi.x - b.lo.x + 2 * w) * double(b.hi.y - b.lo.y + 2 * w) *
                 double(b.hi.z - b.lo.z + 2 * w);
    for (size_t i = 0; i < s.size(); ++i) {
        if (KindOf(s.pos[i]) != int(ParticleKind::Fluid)) continue;
        const Vec4 x = s.pos[i];
        if (x.x > b.lo.x - w && x.x < b.hi.x + w && x.y > b.lo.y - w && x.y < b.hi.y + w &&
            x.z > b.lo.z - w && x.z < b.hi.z + w)
            vol -= mass / double(s.density[i]);
    }
    return vol;
}

bool Far(Vec3 x, const Box& body, const Box& tank, float h);

/// The free surface of the far water: the mean over its columns (cells d x d) of the highest
/// particle's centre plus d/2 (m).
double FarSurface(const HostParticles& s, const Box& body, const Box& tank, float h, float d) {
    const int nx = int(std::lround((tank.hi.x - tank.lo.x) / d));
    const int ny = int(std::lround((tank.hi.y - tank.lo.y) / d));
    std::vector<float> top(size_t(nx) * size_t(ny), -1.0f);
    for (size_t i = 0; i < s.size(); ++i) {
        if (KindOf(s.pos[i]) != int(ParticleKind::Fluid)) continue;
        const Vec3 x = Xyz(s.pos[i]);
        const int cx = std::clamp(int((x.x - tank.lo.x) / d), 0, nx - 1);
        const int cy = std::clamp(int((x.y - tank.lo.y) / d), 0, ny - 1);
        const Vec3 centre{tank.lo.x + (float(cx) + 0.5f) * d, tank.lo.y + (float(cy) + 0.5f) * d,
                          x.z};
        if (!Far(centre, body, tank, h)) continue;
        float& t = top[size_t(cy) * size_t(nx) + size_t(cx)];
        t = std::max(t, x.z);
    }
    double sum = 0;
    long n = 0;
    for (float t : top)
        if (t >= 0.0f) sum += double(t) + 0.5 * d, ++n;
    return n ? sum / double(n) : 0.0;
}

/// Far water: more than h from the body's box and from the tank's walls.
bool Far(Vec3 x, const Box& body, const Box& tank, float h) {
    const bool overBody =
        x.x > body.lo.x - h && x.x < body.hi.x + h && x.y > body.lo.y - h && x.y < body.hi.y + h;
    const bool byWall =
        x.x < tank.lo.x + h || x.x > tank.hi.x - h || x.y < tank.lo.y + h || x.y > tank.hi.y - h;
    return !overBody && !byWall;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"hold a box in the buoyancy tank and measure the water's lift on it"};
    int res = 12;
    float width = 0.4f, height = 0.25f, bottom = 0.375f, time = 2.0f, window = 1.0f;
    std::string device = "cpu";
    bool nobody = false;
    int every = 3;
    std::string dump;  // snapshot every 3rd step: odd, so both parities of the alternation count
    app.add_option("--resolution", res, "particles per 0.5 m of depth");
    app.add_option("--width", width, "body width (m)");
    app.add_option("--height", height, "body height (m)");
    app.add_option("--bottom", bottom, "body bottom z (m), snapped to the lattice");
    app.add_option("--time", time, "simulated seconds");
    app.add_option("--window", window, "averaging window at the end (s)");
    app.add_option("--device", device, "cpu or cuda");
    app.add_flag("--no-body", nobody, "the tank without the box (its place still measured)");
    app.add_option("--dump", dump, "write the mean state (x y z kind mean_p mean_z) here");
    app.add_option("--every", every, "snapshot every N-th step of the window (0: none)");
    CLI11_PARSE(app, argc, argv);
    const Backend backend = device == "cuda" ? Backend::Cuda : Backend::Cpu;
    const float lo = 0.5f * (1.0f - width);
    const Box box{{lo, lo, bottom}, {lo + width, lo + width, bottom + height}};
    BodyTankScene sc = MakeBodyTankScene(1.0f, 1.0f, 0.5f, res, {box}, backend);
    if (nobody) {  // the same box (snapped) for the measurements, no particles in it
        sc.particles = MakeBodyTankScene(1.0f, 1.0f, 0.5f, res, {}, backend).particles;
        sc.boxIds[0].clear();
    }
    Simulation sim(sc.config, sc.particles);
    const Box& b = sc.boxes[0];
    if (!nobody) AttachBoxAsBody(sim, sc, 0, 0.5f * (b.lo + b.hi));
    const double d = sc.spacing, rho0 = sc.config.sph.restDensity;
    const float h = sc.config.sph.supportRadius;
    const double area = double(b.hi.x - b.lo.x) * double(b.hi.y - b.lo.y);
    const double c0 = sc.config.sph.soundSpeed;
    const double massLevel = 0.5 * (1.0 - kG * 0.5 / (2.0 * c0 * c0));
    const size_t n = sc.particles.size();
    std::vector<double> pSum(n, 0.0), zSum(n, 0.0);
    double lift = 0, part[3] = {0, 0, 0}, interval = 0, intervalN = 0, nextPrint = 0.5;
    long steps = 0, liftSteps = 0;
    double missing[3] = {0, 0, 0}, surface = 0, excluded = 0;
    while (sim.time() < time - 1e-9) {
        sim.Step(time);
        const double fz = nobody ? 0.0 : sim.BodyLoads()[0].force[2];
        interval += fz, intervalN += 1;
        if (sim.time() >= nextPrint - 1e-9) {
            std::printf("t %.2f lift %.3f N (mean of the last 0.5 s)\n", sim.time(),
                        interval / intervalN);
            nextPrint += 0.5, interval = 0, intervalN = 0;
        }
        if (sim.time() < time - window) continue;
        lift += fz;
        ++liftSteps;
        if (every == 0 || liftSteps % every != 0) continue;
        ++steps;
        const HostParticles s = sim.Snapshot();
        for (size_t i = 0; i < n; ++i)
            if (KindOf(s.pos[i]) == int(ParticleKind::Fluid))
                pSum[i] += s.pressure[i], zSum[i] += s.pos[i].z;
        if (!nobody) PartForces(s, sc, sc.boxIds[0], false, 0.0, part);
        Depletion(s, b, 2.0 * sc.spacing, sc.config.sph.particleMass, missing);
        surface += FarSurface(s, b, sc.tank, h, float(d));
        excluded += Excluded(s, b, 2.0 * d, sc.config.sph.particleMass);
    }
    lift /= double(liftSteps);
    for (double& f : part) f /= double(std::max(steps, 1L));
    // The hydrostatic level of the far water, from its mean pressures: p = rho0 g (H - z).
    HostParticles last = sim.Snapshot();
    double levelSum = 0;
    long levelN = 0;
    for (size_t i = 0; i < n; ++i) {
        if (KindOf(last.pos[i]) != int(ParticleKind::Fluid)) continue;
        const double z = zSum[i] / double(steps), p = pSum[i] / double(steps);
        const Vec3 x{last.pos[i].x, last.pos[i].y, float(z)};
        if (!Far(x, b, sc.tank, h) || z < h || z > 0.5 - h) continue;
        levelSum += p / (rho0 * kG) + z, ++levelN;
    }
    const double level = levelSum / double(levelN);
    // The far water's pressure gradient: least squares p = a - G z over the same particles.
    double sz = 0, sp = 0, szz = 0, szp = 0, cnt = 0;
    for (size_t i = 0; i < n && steps > 0; ++i) {
        if (KindOf(last.pos[i]) != int(ParticleKind::Fluid)) continue;
        const double z = zSum[i] / double(steps), p = pSum[i] / double(steps);
        const Vec3 x{last.pos[i].x, last.pos[i].y, float(z)};
        if (!Far(x, b, sc.tank, h) || z < h || z > 0.5 - h) continue;
        sz += z, sp += p, szz += z * z, szp += z * p, cnt += 1;
    }
    const double slope = (cnt * szp - sz * sp) / (cnt * szz - sz * sz);
    std::printf("far water's pressure gradient -dp/dz = %.1f Pa/m = %.4f rho0 g (%.0f particles)\n",
                -slope, -slope / (rho0 * kG), cnt);
    if (!dump.empty()) {
        FILE* out = std::fopen(dump.c_str(), "w");
        for (size_t i = 0; i < n; ++i)
            std::fprintf(out, "%.6f %.6f %.6f %d %.3f %.6f\n", last.pos[i].x, last.pos[i].y,
                         last.pos[i].z, KindOf(last.pos[i]), steps ? pSum[i] / double(steps) : 0.0,
                         steps ? zSum[i] / double(steps) : 0.0);
        std::fclose(out);
    }
    const double top = double(b.hi.z - b.lo.z);
    const double sub = std::clamp(massLevel - double(b.lo.z), 0.0, top);
    const double arch = rho0 * kG * area * sub;
    const double face = rho0 * kG * area * d;  // the lift of one spacing of head on the bottom
    std::printf(
        "res %d d %.5f body %.4f x %.4f x %.4f m bottom %.4f m (%zu particles), %ld steps\n", res,
        d, b.hi.x - b.lo.x, b.hi.y - b.lo.y, top, b.lo.z, sc.boxIds[0].size(), steps);
    std::printf(
        "levels: mass coordinate %.5f m, far water's pressure %.5f m (%+.3f d), far "
        "surface %.5f m (%+.3f d)\n",
        massLevel, level, (level - massLevel) / d, surface / double(std::max(steps, 1L)),
        (surface / double(std::max(steps, 1L)) - massLevel) / d);
    std::printf(
        "lift %.4f N, rho0 g V_sub %.4f N (V_sub %.1f d^3 to the mass level): ratio "
        "%.4f, excess %.3f d of head over the bottom\n",
        lift, arch, area * sub / (d * d * d), lift / arch, (lift - arch) / face);
    if (steps > 0) {
        const double d3 = d * d * d;
        std::printf(
            "water missing within 2 d of the faces: bottom %.2f top %.2f sides %.2f d^3 "
            "(total %.2f d^3 = %.3f d of head over the bottom)\n",
            missing[0] / steps / d3, missing[1] / steps / d3, missing[2] / steps / d3,
            (missing[0] + missing[1] + missing[2]) / steps / d3,
            (missing[0] + missing[1] + missing[2]) / steps / (area * d));
        const double vx = excluded / double(steps);
        std::printf(
            "water excluded from the box grown by 2 d: %.2f d^3 (the box %.1f d^3); "
            "rho0 g times it %.4f N, lift / that %.4f\n",
            vx / d3, area * top / d3, rho0 * kG * vx, lift / (rho0 * kG * vx));
    }
    if (!nobody) {
        double exact[3] = {0, 0, 0};
        PartForces(last, sc, sc.boxIds[0], true, level, exact);
        std::printf("by part (mean over steps): bottom %.3f side %.3f top %.3f (sum %.3f N)\n",
                    part[0], part[1], part[2], part[0] + part[1] + part[2]);
        std::printf(
            "exact hydrostatics to the far level, last positions: bottom %.3f side %.3f "
            "top %.3f (sum %.3f N)\n",
            exact[0], exact[1], exact[2], exact[0] + exact[1] + exact[2]);
    }
    // Mean pressure against rho0 g (H - z), by layer: far water, under and over the body.
    std::printf("layer z (m): p - rho0 g (H - z), Pa [d of head]: far | under body | over body\n");
    const int layers = int(std::lround(0.6 / d));
    std::vector<double> acc(size_t(layers) * 6, 0.0);
    for (size_t i = 0; i < n; ++i) {
        if (KindOf(last.pos[i]) != int(ParticleKind::Fluid)) continue;
        const double z = zSum[i] / double(steps), p = pSum[i] / double(steps);
        const int l = int(std::floor(z / d));
        if (l < 0 || l >= layers) continue;
        const Vec3 x = Xyz(last.pos[i]);
        const bool foot = x.x > b.lo.x && x.x < b.hi.x && x.y > b.lo.y && x.y < b.hi.y;
        const int col = Far(x, b, sc.tank, h) ? 0 : (foot ? (z < b.lo.z ? 1 : 2) : -1);
        if (col < 0) continue;
        acc[size_t(l) * 6 + size_t(col) * 2] += p - rho0 * kG * (level - z);
        acc[size_t(l) * 6 + size_t(col) * 2 + 1] += 1;
    }
    const double head = rho0 * kG * d;
    for (int l = 0; l < layers; ++l) {
        std::printf("%.4f", (l + 0.5) * d);
        for (int col = 0; col < 3; ++col) {
            const double cnt = acc[size_t(l) * 6 + size_t(col) * 2 + 1];
            if (cnt > 0) {
                const double e = acc[size_t(l) * 6 + size_t(col) * 2] / cnt;
                std::printf("  %8.1f [%+.3f]", e, e / head);
            } else {
                std::printf("  %17s", "-");
            }
        }
        std::printf("\n");
    }
    return 0;
}

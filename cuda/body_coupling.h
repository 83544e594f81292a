// Two-way coupling of rigid bodies with the SPH water (Akinci et al. 2012, Sec. 5): the body's
// particles are boundary particles that move with their body, and the fluid's force on each of
// them is the exact opposite of the boundary term AccelerationAt applies to the fluid from it.
// Per-particle gathers, written once for both compilers; the per-body sums are made on the host
// in a fixed order (no float atomics), so the same input gives the same bits.
#pragma once

#include "body_pose.h"
#include "neighbour_grid.h"
#include "particles.h"
#include "sph_params.h"
#include "step_functions.h"

namespace strata {

/// The body arrays that travel with the particles through the per-step sort, and the poses.
struct BodyView {
    int32_t* body;  ///< body index, -1 for particles of no body
    Vec4* offset;   ///< body-frame offset o_i (w unused)
    const BodyPose* poses;
    Vec4* force;  ///< the fluid's force on the particle (N; w unused), body particles only
};

/// Places body particle i at its body's pose and gives it the velocity of the body's material
/// there, v + omega x r (the boundary terms read the solid's velocity).
STRATA_HD inline void BodyParticlePoseAt(int i, const ParticleView& p, const BodyView& b) {
    const int body = b.body[i];
    if (body < 0 || KindOf(p.pos[i]) == int(ParticleKind::Dissolved)) return;
    const BodyPose q = b.poses[body];
    const Vec3 o = Xyz(b.offset[i]);
    const Vec3 r{Dot(q.row0, o), Dot(q.row1, o), Dot(q.row2, o)};
    p.pos[i] = MakeVec4(q.centre + r, p.pos[i].w);
    p.vel[i] = MakeVec4(q.velocity + Cross(q.angularVelocity, r), 0.0f);
}

/// Marks body particles for MirroredPressureSum's hydrostatic extrapolation (rhoP.y = 1; solids
/// keep their boundary weight in rhoP.x and nothing else in rhoP.y). Runs after SolidVolumeAt,
/// which writes (Psi, 0).
STRATA_HD inline void MarkBodyParticleAt(int i, const ParticleView& p, const BodyView& b) {
    if (b.body[i] >= 0) p.rhoP[i].y = 1.0f;
}

/// The fluid's force on body particle b: for every fluid neighbour f, minus m times the boundary
/// acceleration AccelerationAt gives f from b (Akinci et al. 2012 Eq. 10 mirrored, and Eq. 11's
/// reaction), term for term:
///   pressure   a_f += -Psi_b (p_f + p_b) / rho_f^2 gradW(x_f - x_b)   (withPressure: WCSPH;
///              p_b extrapolated hydrostatically, MirroredPressureSum)
///   viscosity  a_f += -Psi_b Pi_fb gradW(x_f - x_b)                  (BodyViscosityPi)
///   friction   a_f += 2 nu_b (Psi_b / rho_f) (r_fb . gradW) / (r^2 + eta^2) v_fb  (walls only)
/// so F_b = -m sum_f a_f|_b and sum_b F_b = -sum_f m a_f|_bodies to float rounding.
STRATA_HD inline void BodyFluidForceAt(int i, const ParticleView& p, const GridView& g,
                                       const StepConstants& c, bool withPressure,
                                       const BodyView& b) {
    if (b.body[i] < 0) return;
    const Vec4 xb4 = p.pos[i];
    const int kb = KindOf(xb4);
    const Vec3 vb = Xyz(p.vel[i]);
    const float psi = p.rhoP[i].x;
    const float eta2 = 0.01f * c.kernel.h * c.kernel.h;
    Vec3 f{0.0f, 0.0f, 0.0f};
    ForEachNeighbourInSupport(i, p, g, c, [&](uint32_t j, int kj, Vec3 rbf, float r2) {
        if (kj != int(ParticleKind::Fluid)) return;
        const Vec3 rfb = (-1.0f) * rbf;
        const float r = sqrtf(r2);
        const Vec3 gradW = CubicGradW(rfb, r, c.kernel);
        const Vec2 rpf = p.rhoP[j];
        Vec3 af{0.0f, 0.0f, 0.0f};
        if (withPressure) af += (-psi * MirroredPressureSum(rpf, p.rhoP[i].y, rfb, c)) * gradW;
        const Vec3 vfb = Xyz(p.vel[j]) - vb;
        af += (-psi * BodyViscosityPi(p.rhoP[i].y, rpf.x, Dot(vfb, rfb), r2, eta2, c)) * gradW;
        if (kb == int(ParticleKind::Boundary)) {
            af += (2.0f * c.wallViscosity * (psi / rpf.x) * Dot(rfb, gradW) / (r2 + eta2)) * vfb;
        }
        f += (-c.mass) * af;
    });
    b.force[i] = MakeVec4(f, 0.0f);
}

}  // namespace strata

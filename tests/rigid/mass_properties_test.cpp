// Mass properties of lattice bodies against the analytic box and sphere, and the principal
// frame.
#include "src/rigid/mass_properties.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "src/common/error.h"
#include "src/rigid/rigid_body.h"

namespace strata {
namespace {

std::vector<Eigen::Vector3d> LatticeBox(int nx, int ny, int nz, double d,
                                        const Eigen::Vector3d& origin,
                                        const Eigen::Matrix3d& rotation) {
    std::vector<Eigen::Vector3d> p;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                p.push_back(origin + rotation * (d * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)));
    return p;
}

// N cubes of side d filling a box a x b x c: I_xx = M (b^2 + c^2) / 12 exactly, since
// sum_j ((j + 1/2 - n/2) d)^2 = M d^2 (n^2 - 1) / 12 per unit mass and each cube adds d^2 / 6.
TEST(LatticeMassProperties, LatticeBoxHasTheAnalyticBoxInertia) {
    const double d = 0.3, rho = 2600.0;
    const int nx = 7, ny = 4, nz = 3;
    const Eigen::Vector3d origin(1000.0, -250.0, 40.0);  // far from 0: no cancellation
    const MassProperties p = LatticeMassProperties(
        LatticeBox(nx, ny, nz, d, origin, Eigen::Matrix3d::Identity()), d, rho);
    const double a = nx * d, b = ny * d, c = nz * d, M = rho * a * b * c;
    EXPECT_NEAR(p.mass, M, 1e-12 * M);
    EXPECT_LT((p.centre - (origin + 0.5 * Eigen::Vector3d(a, b, c))).norm(), 1e-12 * 1000.0);
    Eigen::Matrix3d want = Eigen::Matrix3d::Zero();
    want.diagonal() << M * (b * b + c * c) / 12, M * (a * a + c * c) / 12, M * (a * a + b * b) / 12;
    EXPECT_LT((p.inertia - want).norm(), 1e-9 * want.norm()) << p.inertia;
}

TEST(LatticeMassProperties, RotatedBoxHasTheRotatedTensor) {
    const double d = 0.25, rho = 2000.0;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
    const MassProperties axis = LatticeMassProperties(
        LatticeBox(5, 3, 2, d, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()), d, rho);
    const MassProperties turned =
        LatticeMassProperties(LatticeBox(5, 3, 2, d, Eigen::Vector3d(3, 4, 5), r), d, rho);
    const Eigen::Matrix3d want = r * axis.inertia * r.transpose();
    EXPECT_LT((turned.inertia - want).norm(), 1e-10 * want.norm());
}

/// Lattice points within `radius` of `centre` (a lattice point), spacing d.
std::vector<Eigen::Vector3d> LatticeSphere(double radius, double d, const Eigen::Vector3d& centre) {
    const int n = int(radius / d) + 1;
    std::vector<Eigen::Vector3d> p;
    for (int k = -n; k <= n; ++k)
        for (int j = -n; j <= n; ++j)
            for (int i = -n; i <= n; ++i) {
                const Eigen::Vector3d r = d * Eigen::Vector3d(i, j, k);
                if (r.norm() <= radius) p.push_back(centre + r);
            }
    return p;
}

/// |I / (2/5 M R_v^2) - 1| for a lattice sphere of radius/d = `cells`, R_v the radius of the
/// sphere of the same volume (N d^3 = 4/3 pi R_v^3); checks the tensor is isotropic.
double SphereInertiaError(int cells) {
    const double d = 0.1, rho = 2500.0;
    const Eigen::Vector3d centre(200.0, -30.0, 7.0);
    const std::vector<Eigen::Vector3d> pts = LatticeSphere(cells * d, d, centre);
    const MassProperties p = LatticeMassProperties(pts, d, rho);
    const double rv = std::cbrt(3.0 * double(pts.size()) / (4.0 * M_PI)) * d;
    const double want = 0.4 * p.mass * rv * rv;
    // Cubic symmetry about a lattice point: I is a multiple of the identity.
    EXPECT_LT((p.inertia - p.inertia(0, 0) * Eigen::Matrix3d::Identity()).norm(),
              1e-9 * p.inertia(0, 0));
    EXPECT_LT((p.centre - centre).norm(), 1e-9);
    return std::fabs(p.inertia(0, 0) / want - 1.0);
}

// A sphere of lattice cubes against the solid sphere's 2/5 M R^2: the staircase surface is all
// that differs, second order in d / R (measured 0.63 % at R = 8 d, 0.155 % at 16 d).
TEST(LatticeMassProperties, LatticeSphereConvergesToTheSolidSphere) {
    const double coarse = SphereInertiaError(8), fine = SphereInertiaError(16);
    std::printf("sphere inertia error %.3g at R = 8 d, %.3g at 16 d\n", coarse, fine);
    EXPECT_LT(coarse, 0.01);
    EXPECT_LT(fine, 0.002);
    EXPECT_GT(coarse / fine, 3.0);
    EXPECT_LT(coarse / fine, 5.0);
}

TEST(LatticeMassProperties, OneParticleIsACube) {
    const MassProperties p = LatticeMassProperties({Eigen::Vector3d(1, 2, 3)}, 0.5, 1000.0);
    EXPECT_DOUBLE_EQ(p.mass, 125.0);
    EXPECT_TRUE(p.inertia.isApprox(Eigen::Matrix3d::Identity() * 125.0 * 0.25 / 6.0));
}

TEST(LatticeMassProperties, RefusesNoParticlesOrBadSpacing) {
    EXPECT_THROW(LatticeMassProperties({}, 0.1, 1000.0), Error);
    EXPECT_THROW(LatticeMassProperties({Eigen::Vector3d::Zero()}, 0.0, 1000.0), Error);
    EXPECT_THROW(LatticeMassProperties({Eigen::Vector3d::Zero()}, 0.1, -1.0), Error);
}

TEST(RigidBody, PrincipalFrameDiagonalisesTheInertia) {
    const double d = 0.2;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
    const std::vector<Eigen::Vector3d> pts = LatticeBox(6, 4, 2, d, Eigen::Vector3d(1, 1, 1), r);
    const RigidBody body(pts, d, 2500.0);
    const MassProperties p = LatticeMassProperties(pts, d, 2500.0);
    EXPECT_LT((body.InertiaWorld() - p.inertia).norm(), 1e-10 * p.inertia.norm());
    EXPECT_NEAR(body.Rotation().determinant(), 1.0, 1e-12);
    for (size_t i = 0; i < pts.size(); ++i)
        EXPECT_LT((body.ParticlePosition(i) - pts[i]).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(body.KineticEnergy(), 0.0);
    const Eigen::Vector3d v(1, 2, 3), w(0.3, -0.2, 0.1);
    RigidBody moving = body;
    moving.SetVelocity(v, w);
    EXPECT_LT((moving.AngularVelocity() - w).norm(), 1e-12);
    EXPECT_NEAR(moving.KineticEnergy(),
                0.5 * body.mass() * v.squaredNorm() + 0.5 * w.dot(p.inertia * w),
                1e-10 * moving.KineticEnergy());
    const Eigen::Vector3d x = moving.ParticlePosition(5);
    EXPECT_LT((moving.PointVelocity(x) - (v + w.cross(x - moving.centre))).norm(), 1e-12);
}

// A turned, moving block loses its upper half (dissolved): what is left has the mass, centre
// and inertia of that half, its particles stay where they were and move as they did.
TEST(RigidBody, WhatIsLeftOfABodyIsTheBodyOfItsRemainingParticles) {
    const double d = 0.2;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
    const std::vector<Eigen::Vector3d> pts = LatticeBox(4, 3, 4, d, Eigen::Vector3d(2, 1, 0), r);
    RigidBody body(pts, d, 2500.0);
    body.SetVelocity({0.5, -1.0, 0.2}, {0.4, 0.3, -0.8});
    std::vector<uint8_t> keep(pts.size());
    std::vector<Eigen::Vector3d> kept;
    for (size_t i = 0; i < pts.size(); ++i) {
        keep[i] = i < pts.size() / 2;  // the lower two layers
        if (keep[i]) kept.push_back(pts[i]);
    }
    const RigidBody left = body.Without(keep);
    const MassProperties want = LatticeMassProperties(kept, d, 2500.0);
    EXPECT_EQ(left.size(), kept.size());
    EXPECT_NEAR(left.mass(), 0.5 * body.mass(), 1e-9 * body.mass());
    EXPECT_LT((left.centre - want.centre).norm(), 1e-12);
    EXPECT_LT((left.InertiaWorld() - want.inertia).norm(), 1e-10 * want.inertia.norm());
    EXPECT_LT((left.AngularVelocity() - body.AngularVelocity()).norm(), 1e-12);
    for (size_t k = 0, i = 0; i < pts.size(); ++i) {
        if (!keep[i]) continue;
        EXPECT_LT((left.ParticlePosition(k) - body.ParticlePosition(i)).norm(), 1e-12);
        EXPECT_LT((left.PointVelocity(left.ParticlePosition(k)) -
                   body.PointVelocity(body.ParticlePosition(i)))
                      .norm(),
                  1e-12);
        ++k;
    }
    // The cut face is surface now: every kept particle of the lower half is on it or was.
    EXPECT_EQ(left.surfaceParticles().size(), kept.size());
    EXPECT_THROW(body.Without(std::vector<uint8_t>(pts.size(), 0)), Error);
    EXPECT_THROW(body.Without({1}), Error);
}

}  // namespace
}  // namespace strata

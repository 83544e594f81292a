// Kernel normalisation, gradient symmetry and the kernel gradient's consistency with W.
#include <gtest/gtest.h>

#include <cmath>

#include "cuda/sph_kernels.h"

namespace strata {
namespace {

/// Integrates f over the ball of radius h on a fine midpoint grid.
template <class F>
double IntegrateBall(float h, int n, F f) {
    const double dx = 2.0 * h / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                const double x = -h + (i + 0.5) * dx, y = -h + (j + 0.5) * dx,
                             z = -h + (k + 0.5) * dx;
                sum += f(x, y, z) * dx * dx * dx;
            }
    return sum;
}

TEST(Kernels, CubicSplineIntegratesToOne) {
    for (float h : {0.1f, 1.0f, 2.5f}) {
        const KernelConstants k = MakeKernelConstants(h);
        const double integral = IntegrateBall(h, 120, [&](double x, double y, double z) {
            return CubicW(float(std::sqrt(x * x + y * y + z * z)), k);
        });
        EXPECT_NEAR(integral, 1.0, 2e-3) << "h=" << h;
    }
}

TEST(Kernels, Poly6IntegratesToOne) {
    const KernelConstants k = MakeKernelConstants(0.7f);
    const double integral = IntegrateBall(0.7f, 120, [&](double x, double y, double z) {
        return Poly6W(float(x * x + y * y + z * z), k);
    });
    EXPECT_NEAR(integral, 1.0, 2e-3);
}

TEST(Kernels, CompactSupportAndPositivity) {
    const KernelConstants k = MakeKernelConstants(1.0f);
    EXPECT_EQ(CubicW(1.0f, k), 0.0f);
    EXPECT_EQ(CubicW(1.5f, k), 0.0f);
    EXPECT_EQ(Poly6W(1.0f, k), 0.0f);
    for (float r = 0.0f; r < 1.0f; r += 0.01f) EXPECT_GT(CubicW(r, k), 0.0f) << r;
}

TEST(Kernels, GradientIsAntisymmetricAndMatchesFiniteDifference) {
    const KernelConstants k = MakeKernelConstants(1.0f);
    const Vec3 samples[] = {{0.1f, 0.2f, -0.3f}, {0.5f, 0.1f, 0.2f}, {-0.2f, 0.7f, 0.1f}};
    for (Vec3 r : samples) {
        const float len = std::sqrt(Norm2(r));
        const Vec3 g = CubicGradW(r, len, k);
        const Vec3 gm = CubicGradW(-1.0f * r, len, k);
        EXPECT_FLOAT_EQ(g.x, -gm.x);
        EXPECT_FLOAT_EQ(g.y, -gm.y);
        EXPECT_FLOAT_EQ(g.z, -gm.z);
        const float e = 1e-3f;
        const float fdx = (CubicW(std::sqrt(Norm2(r + Vec3{e, 0, 0})), k) -
                           CubicW(std::sqrt(Norm2(r - Vec3{e, 0, 0})), k)) /
                          (2 * e);
        EXPECT_NEAR(g.x, fdx, 2e-3f * std::fabs(k.cubicGrad));
    }
}

TEST(Kernels, LatticeSumIsRestDensity) {
    // A cubic lattice of spacing d with h = 2d sums to 1/d^3 (what the boundary volume assumes).
    const float d = 0.1f;
    const KernelConstants k = MakeKernelConstants(2.0f * d);
    double sum = 0.0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int l = -3; l <= 3; ++l)
                sum += CubicW(d * std::sqrt(float(i * i + j * j + l * l)), k);
    EXPECT_NEAR(sum * d * d * d, 1.0, 1e-3);
}

}  // namespace
}  // namespace strata

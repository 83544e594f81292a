// Smoothing kernels with compact support radius h (W = 0 for r >= h), normalised in 3-D.
#pragma once

#include "platform.h"

namespace strata {

/// Precomputed kernel constants for one support radius h.
struct KernelConstants {
    float h;          ///< support radius (m)
    float h2;         ///< h^2
    float invH;       ///< 1/h
    float cubicNorm;  ///< 8 / (pi h^3): cubic spline normalisation (Monaghan 1992, support h)
    float cubicGrad;  ///< 48 / (pi h^4): cubic spline gradient factor
    float poly6Norm;  ///< 315 / (64 pi h^9): poly6 (Mueller et al. 2003), used by Eq. 3
};

inline KernelConstants MakeKernelConstants(float h) {
    const float pi = 3.14159265358979f;
    return {h,
            h * h,
            1.0f / h,
            8.0f / (pi * h * h * h),
            48.0f / (pi * h * h * h * h),
            315.0f / (64.0f * pi * std::pow(h, 9.0f))};
}

/// Cubic spline W(r) with q = r/h (SPlisHSPlasH's CubicKernel convention, support radius h).
STRATA_HD inline float CubicW(float r, const KernelConstants& k) {
    const float q = r * k.invH;
    if (q >= 1.0f) return 0.0f;
    if (q <= 0.5f) return k.cubicNorm * (6.0f * q * q * (q - 1.0f) + 1.0f);
    const float t = 1.0f - q;
    return k.cubicNorm * 2.0f * t * t * t;
}

/// Gradient of CubicW with respect to x_i, for rij = x_i - x_j and r = |rij| > 0.
STRATA_HD inline Vec3 CubicGradW(Vec3 rij, float r, const KernelConstants& k) {
    const float q = r * k.invH;
    if (q >= 1.0f || r <= 1e-9f * k.h) return {0.0f, 0.0f, 0.0f};
    float dWdq;  // d(W/cubicNorm)/dq * (1/6) folded into cubicGrad = 6 * cubicNorm / h
    if (q <= 0.5f) {
        dWdq = q * (3.0f * q - 2.0f);
    } else {
        const float t = 1.0f - q;
        dWdq = -t * t;
    }
    return (k.cubicGrad * dWdq / r) * rij;
}

/// Poly6 W(r^2) (Mueller et al. 2003): the kernel Eq. 3 of the dissolution paper names.
STRATA_HD inline float Poly6W(float r2, const KernelConstants& k) {
    const float d = k.h2 - r2;
    return d > 0.0f ? k.poly6Norm * d * d * d : 0.0f;
}

}  // namespace strata

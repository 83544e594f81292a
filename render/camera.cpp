// Cameras: look-at, perspective and orthographic matrices built by hand (no GLU).
#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strata::render {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Mat4 Identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 ScaleZ(double s) {
    Mat4 m = Identity();
    m[10] = s;
    return m;
}

/// The camera's math is double precision (its matrices go to glLoadMatrixd), apart from the
/// float Vec3 of vertices. Not Eigen::Vector3d: its dot products and norms associate the sums
/// differently (a0 + (a1 + a2) for three terms), which could change the renders' bits.
using V3 = std::array<double, 3>;

V3 Cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

V3 Normalized(const V3& v) {
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {v[0] / len, v[1] / len, v[2] / len};
}

Mat4 LookAt(const V3& eye, const V3& target, V3 up) {
    const V3 f = Normalized({target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]});
    if (std::fabs(f[0] * up[0] + f[1] * up[1] + f[2] * up[2]) > 0.999) up = {0.0, 1.0, 0.0};
    const V3 s = Normalized(Cross(f, up));
    const V3 u = Cross(s, f);
    Mat4 m = Identity();
    for (int i = 0; i < 3; ++i) {
        m[i * 4 + 0] = s[i];
        m[i * 4 + 1] = u[i];
        m[i * 4 + 2] = -f[i];
    }
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
    return m;
}

Mat4 Perspective(double fovyDeg, double aspect, double zNear, double zFar) {
    const double f = 1.0 / std::tan(0.5 * fovyDeg * kDeg);
    Mat4 m{};
    m[0] = f / aspect;
    m[5] = f;
    m[10] = (zFar + zNear) / (zNear - zFar);
    m[11] = -1.0;
    m[14] = 2.0 * zFar * zNear / (zNear - zFar);
    return m;
}

Mat4 Ortho(double l, double r, double b, double t, double n, double f) {
    Mat4 m = Identity();
    m[0] = 2.0 / (r - l);
    m[5] = 2.0 / (t - b);
    m[10] = -2.0 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
    return m;
}

struct Basis {
    V3 s, u, f;  // right, up, forward (from the eye towards the target)
};

Basis OrbitBasis(const OrbitCamera& camera) {
    const V3 dir = DirectionFromAngles(camera.azimuthDeg, camera.elevationDeg);
    const V3 f = {-dir[0], -dir[1], -dir[2]};
    V3 up = {0.0, 0.0, 1.0};
    if (std::fabs(f[2]) > 0.999) up = {0.0, 1.0, 0.0};  // looking straight down or up
    const V3 side = Normalized(Cross(f, up));
    return {side, Cross(side, f), f};
}

// The eight corners of `bounds` (z scaled) relative to its centre.
std::array<V3, 8> Corners(const Bounds& bounds, double zScale) {
    const Vec3 c = bounds.Center();
    std::array<V3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        corners[i] = {double((i & 1) ? bounds.max[0] : bounds.min[0]) - c[0],
                      double((i & 2) ? bounds.max[1] : bounds.min[1]) - c[1],
                      (double((i & 4) ? bounds.max[2] : bounds.min[2]) - c[2]) * zScale};
    }
    return corners;
}

double Dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

double HalfFovY(const OrbitCamera& camera) {
    return 0.5 * std::clamp(camera.fovDeg, 1.0, 170.0) * kDeg;
}

}  // namespace

std::array<double, 3> DirectionFromAngles(double azimuthDeg, double elevationDeg) {
    const double az = azimuthDeg * kDeg, el = elevationDeg * kDeg;
    return {std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
}

double FitDistance(const OrbitCamera& camera, const Bounds& bounds, double aspect,
                   double verticalExaggeration) {
    // A corner v (relative to the target) projects to x = s.v / (d + f.v) in units of the
    // half-width tan(halfX); requiring |x| <= kFill * tan(halfX), likewise for y, bounds d.
    constexpr double kFill = 0.92;
    const Basis b = OrbitBasis(camera);
    const double tanY = std::tan(HalfFovY(camera));
    const double tanX = tanY * aspect;
    double distance = 1e-3;
    for (const V3& v : Corners(bounds, verticalExaggeration)) {
        distance = std::max({distance, std::fabs(Dot(b.s, v)) / (kFill * tanX) - Dot(b.f, v),
                             std::fabs(Dot(b.u, v)) / (kFill * tanY) - Dot(b.f, v)});
    }
    return distance;
}

ViewMatrices OrbitView(const OrbitCamera& camera, const Bounds& bounds, double aspect,
                       double verticalExaggeration) {
    const Vec3 c = bounds.Center();
    const V3 center = {c[0], c[1], c[2] * verticalExaggeration};
    const double distance = camera.distance > 0.0
                                ? camera.distance
                                : FitDistance(camera, bounds, aspect, verticalExaggeration);
    const Basis b = OrbitBasis(camera);
    const V3 eye = {center[0] - distance * b.f[0], center[1] - distance * b.f[1],
                    center[2] - distance * b.f[2]};
    // Depth range from the box corners (tight planes keep the 24-bit depth buffer precise).
    double nearest = 1e300, farthest = -1e300;
    for (const V3& v : Corners(bounds, verticalExaggeration)) {
        nearest = std::min(nearest, distance + Dot(b.f, v));
        farthest = std::max(farthest, distance + Dot(b.f, v));
    }
    const double zFar = std::max(1.1 * farthest, 1e-2);
    const double zNear = std::max(0.9 * nearest, zFar * 1e-3);
    return {Perspective(std::clamp(camera.fovDeg, 1.0, 170.0), aspect, zNear, zFar),
            LookAt(eye, center, b.u), ScaleZ(verticalExaggeration)};
}

ViewMatrices TopDownView(const Bounds& bounds, double aspect, double verticalExaggeration) {
    const Vec3 c = bounds.Center();
    const Vec3 e = bounds.Extent();
    double halfW = std::max(0.5 * e[0], 1e-3), halfH = std::max(0.5 * e[1], 1e-3);
    if (halfW / halfH < aspect) {
        halfW = halfH * aspect;
    } else {
        halfH = halfW / aspect;
    }
    const double zTop = bounds.max[2] * verticalExaggeration + 1.0;
    const double zBottom = bounds.min[2] * verticalExaggeration - 1.0;
    // Eye space = world space: looking down -z, so near = -zTop and far = -zBottom.
    return {Ortho(c[0] - halfW, c[0] + halfW, c[1] - halfH, c[1] + halfH, -zTop, -zBottom),
            Identity(), ScaleZ(verticalExaggeration)};
}

}  // namespace strata::render

// Cameras: a perspective orbit camera framing the scene bounds and a top-down orthographic view.
#pragma once

#include <array>

#include "render/mesh.h"

namespace strata::render {

/// Column-major 4x4 matrices, ready for glLoadMatrixd.
using Mat4 = std::array<double, 16>;

/// Projection and view matrices. `view` maps world to eye space without the vertical
/// exaggeration, `model` applies it (a z scale), so lights can be placed in world space.
struct ViewMatrices {
    Mat4 projection;
    Mat4 view;
    Mat4 model;
};

/// A perspective camera orbiting the scene. Angles use the compass convention shared with
/// the sun: azimuth is the direction from the target to the camera, clockwise from north
/// (+y), so 180 looks north from the south; elevation is above the horizon.
struct OrbitCamera {
    double azimuthDeg = 210.0;
    double elevationDeg = 35.0;
    double distance = 0.0;  ///< metres from the target; <= 0 fits the bounds into the view
    double fovDeg = 35.0;   ///< vertical field of view
};

/// Matrices for `camera` looking at the centre of `bounds` (in exaggerated space) for an
/// image of the given aspect (width / height). Near and far planes hug the bounds.
ViewMatrices OrbitView(const OrbitCamera& camera, const Bounds& bounds, double aspect,
                       double verticalExaggeration = 1.0);

/// The smallest distance at which all eight corners of `bounds` (z exaggerated) lie within
/// the central 92% of the view of `camera`.
double FitDistance(const OrbitCamera& camera, const Bounds& bounds, double aspect,
                   double verticalExaggeration = 1.0);

/// An orthographic view straight down (north up) fitting the x-y extent of `bounds`.
ViewMatrices TopDownView(const Bounds& bounds, double aspect, double verticalExaggeration = 1.0);

/// Unit vector pointing from the ground towards a light (or camera) at the given compass
/// azimuth and elevation, in world coordinates (x east, y north, z up).
std::array<double, 3> DirectionFromAngles(double azimuthDeg, double elevationDeg);

}  // namespace strata::render

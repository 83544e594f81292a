// Mass, centre of mass and inertia tensor of a body made of lattice particles.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace strata {

/// What a body's motion needs of its matter.
struct MassProperties {
    double mass = 0.0;                                  ///< kg
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();   ///< centre of mass (m)
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre, world axes (kg m^2)
};

/// Each point is the centre of a cube of side `spacing` and density `density` (a rock particle):
/// m = rho d^3 each, the centre is their mean, and the inertia about it sums each cube's
/// point-mass term m (|r|^2 1 - r r^T) and its own m d^2 / 6 on the diagonal (a cube of side d
/// about its centre), so a lattice box of a x b x c gets exactly M (b^2 + c^2) / 12 and so on.
/// Throws strata::Error for no points or a non-positive spacing or density.
MassProperties LatticeMassProperties(const std::vector<Eigen::Vector3d>& points, double spacing,
                                     double density);

}  // namespace strata

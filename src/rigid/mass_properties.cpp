// Mass properties of lattice particles: two passes (centre, then second moments about it).
#include "src/rigid/mass_properties.h"

#include "src/common/error.h"

namespace strata {

MassProperties LatticeMassProperties(const std::vector<Eigen::Vector3d>& points, double spacing,
                                     double density) {
    if (points.empty()) throw Error("rigid body", "a body needs at least one particle");
    if (!(spacing > 0.0) || !(density > 0.0))
        throw Error("rigid body", "particle spacing and density must be positive");
    const double m = density * spacing * spacing * spacing;
    MassProperties p;
    p.mass = m * double(points.size());
    for (const Eigen::Vector3d& x : points) p.centre += x;
    p.centre /= double(points.size());
    // Offsets from the centre, not raw second moments: no cancellation far from the origin.
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& x : points) {
        const Eigen::Vector3d r = x - p.centre;
        second += r * r.transpose();
    }
    p.inertia = m * (second.trace() * Eigen::Matrix3d::Identity() - second);
    p.inertia.diagonal().array() += p.mass * spacing * spacing / 6.0;
    return p;
}

}  // namespace strata

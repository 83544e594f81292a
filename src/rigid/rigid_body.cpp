// RigidBody: principal frame from the inertia tensor, world-frame inertia and velocities.
#include "src/rigid/rigid_body.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "src/common/error.h"
#include "src/rigid/mass_properties.h"

namespace strata {

RigidBody::RigidBody(const std::vector<Eigen::Vector3d>& points, double spacing, double density)
    : spacing_(spacing) {
    const MassProperties p = LatticeMassProperties(points, spacing, density);
    mass_ = p.mass;
    centre = p.centre;
    // I = V diag(I_k) V^T; V with det +1 is the rotation from the principal frame to the world.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(p.inertia);
    Eigen::Matrix3d axes = eigen.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    moments_ = eigen.eigenvalues();
    orientation = Eigen::Quaterniond(axes).normalized();
    offsets_.reserve(points.size());
    const Eigen::Matrix3d toBody = orientation.toRotationMatrix().transpose();
    for (const Eigen::Vector3d& x : points) {
        offsets_.push_back(toBody * (x - centre));
        radius_ = std::max(radius_, offsets_.back().norm());
    }
    // The surface: particles with fewer than 6 face neighbours (at one spacing, whatever the
    // lattice's orientation), found through cells of one spacing.
    std::map<std::array<long long, 3>, std::vector<uint32_t>> cells;
    auto cell = [&](const Eigen::Vector3d& x) {
        return std::array<long long, 3>{std::llround(std::floor(x.x() / spacing)),
                                        std::llround(std::floor(x.y() / spacing)),
                                        std::llround(std::floor(x.z() / spacing))};
    };
    for (size_t i = 0; i < points.size(); ++i) cells[cell(points[i])].push_back(uint32_t(i));
    for (size_t i = 0; i < points.size(); ++i) {
        const std::array<long long, 3> c = cell(points[i]);
        int neighbours = 0;
        for (long long a = -1; a <= 1; ++a)
            for (long long b = -1; b <= 1; ++b)
                for (long long e = -1; e <= 1; ++e) {
                    const auto it = cells.find({c[0] + a, c[1] + b, c[2] + e});
                    if (it == cells.end()) continue;
                    for (uint32_t j : it->second) {
                        const double r = (points[j] - points[i]).norm();
                        neighbours += r > 0.5 * spacing && r < 1.2 * spacing ? 1 : 0;
                    }
                }
        if (neighbours < 6) surface_.push_back(uint32_t(i));
    }
}

Eigen::Matrix3d RigidBody::InertiaWorld() const {
    const Eigen::Matrix3d r = Rotation();
    return r * moments_.asDiagonal() * r.transpose();
}

Eigen::Vector3d RigidBody::AngularVelocity() const {
    const Eigen::Matrix3d r = Rotation();
    return r * (r.transpose() * angularMomentum).cwiseQuotient(moments_);
}

Eigen::Vector3d RigidBody::PointVelocity(const Eigen::Vector3d& x) const {
    return Velocity() + AngularVelocity().cross(x - centre);
}

double RigidBody::KineticEnergy() const {
    return 0.5 * momentum.squaredNorm() / mass_ + 0.5 * angularMomentum.dot(AngularVelocity());
}

void RigidBody::SetVelocity(const Eigen::Vector3d& v, const Eigen::Vector3d& omega) {
    momentum = mass_ * v;
    angularMomentum = InertiaWorld() * omega;
}

RigidBody RigidBody::Without(const std::vector<uint8_t>& keep) const {
    if (keep.size() != offsets_.size())
        throw Error("rigid body", "one keep flag per particle expected");
    std::vector<Eigen::Vector3d> points;
    for (size_t i = 0; i < keep.size(); ++i)
        if (keep[i]) points.push_back(ParticlePosition(i));
    if (points.empty()) throw Error("rigid body", "no particle left");
    RigidBody left(points, spacing_, mass_ / (double(offsets_.size()) * std::pow(spacing_, 3)));
    const Eigen::Vector3d omega = AngularVelocity();
    left.SetVelocity(PointVelocity(left.centre), omega);
    return left;
}

}  // namespace strata

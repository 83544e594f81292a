// RigidBody: a rock piece's state (centre, orientation, momenta) and its particles.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace strata {

/// A rigid body of lattice particles. Its body frame is the principal frame of its inertia
/// (centre at the centre of mass, axes the eigenvectors), so I_body is diagonal; `orientation`
/// is the unit quaternion taking body to world coordinates (R). The state is the centre, R,
/// the linear momentum P and the angular momentum L about the centre, both in the world frame:
/// v = P / M, omega = I_world^-1 L with I_world = R I_body R^T.
class RigidBody {
  public:
    /// Particles at world positions `points` (cube centres on a lattice of `spacing`) of
    /// density `density`, at rest. Throws strata::Error as LatticeMassProperties does.
    RigidBody(const std::vector<Eigen::Vector3d>& points, double spacing, double density);

    double mass() const { return mass_; }
    double particleMass() const { return mass_ / double(offsets_.size()); }
    double spacing() const { return spacing_; }
    size_t size() const { return offsets_.size(); }
    /// Principal moments I_1, I_2, I_3 (kg m^2): the diagonal of I_body.
    const Eigen::Vector3d& principalMoments() const { return moments_; }
    /// Particle offsets from the centre in the body frame.
    const std::vector<Eigen::Vector3d>& offsets() const { return offsets_; }
    /// Largest distance of a particle centre from the centre of mass (m).
    double radius() const { return radius_; }
    /// The particles on the body's surface (fewer than 6 face neighbours on its lattice), in
    /// order: only they can touch the ground while no contact is deeper than d / 2.
    const std::vector<uint32_t>& surfaceParticles() const { return surface_; }

    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d momentum = Eigen::Vector3d::Zero();         ///< P (kg m/s)
    Eigen::Vector3d angularMomentum = Eigen::Vector3d::Zero();  ///< L about the centre (kg m^2/s)

    Eigen::Matrix3d Rotation() const { return orientation.toRotationMatrix(); }
    /// I_world = R I_body R^T.
    Eigen::Matrix3d InertiaWorld() const;
    Eigen::Vector3d Velocity() const { return momentum / mass_; }
    /// omega = I_world^-1 L = R I_body^-1 R^T L.
    Eigen::Vector3d AngularVelocity() const;
    /// World position of particle i.
    Eigen::Vector3d ParticlePosition(size_t i) const { return centre + orientation * offsets_[i]; }
    /// Velocity of the body's material at world point x: v + omega x (x - centre).
    Eigen::Vector3d PointVelocity(const Eigen::Vector3d& x) const;
    /// 1/2 M |v|^2 + 1/2 L . omega (J).
    double KineticEnergy() const;
    /// Sets the velocities from v and omega (world frame): P = M v, L = I_world omega.
    void SetVelocity(const Eigen::Vector3d& v, const Eigen::Vector3d& omega);
    /// The body left when only the particles with keep[i] != 0 remain (the rest dissolved): its
    /// particles where they are now (in their order), its own mass, centre and principal frame,
    /// and every kept particle moving as before (v + omega x r at its place; omega unchanged:
    /// the matter that left took its own momentum with it). Throws strata::Error unless keep
    /// has one flag per particle and keeps one at least.
    RigidBody Without(const std::vector<uint8_t>& keep) const;

  private:
    double mass_ = 0.0, spacing_ = 0.0, radius_ = 0.0;
    Eigen::Vector3d moments_ = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> offsets_;
    std::vector<uint32_t> surface_;
};

}  // namespace strata

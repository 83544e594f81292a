// Wrench: a force and a torque about a body's centre; sums of per-particle forces and gravity.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "src/rigid/rigid_body.h"

namespace strata {

/// Total force (N) and torque about the body's centre of mass (N m), world frame.
struct Wrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    Wrench& operator+=(const Wrench& o) {
        force += o.force;
        torque += o.torque;
        return *this;
    }
};

/// Forces acting on the body's particles (forces[i] on particle i at its current position, world
/// frame; the fluid's forces on the body will come this way): their sum, and the sum of
/// (x_i - c) x f_i about the centre c. Summed in particle order, so the same forces give the
/// same bits. Throws strata::Error unless there is one force per particle.
Wrench ParticleForcesWrench(const RigidBody& body, const std::vector<Eigen::Vector3d>& forces);

/// Uniform gravity g (m/s^2): M g at the centre of mass, no torque.
Wrench GravityWrench(const RigidBody& body, const Eigen::Vector3d& g);

}  // namespace strata

// Test bodies: a lattice block of particles, as rock cut loose is.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "src/rigid/rigid_body.h"

namespace strata {

/// nx x ny x nz particles of spacing d, density 2500, the lowest corner's particle cube at
/// `origin` (axis-aligned).
inline RigidBody LatticeBlock(int nx, int ny, int nz, double d, const Eigen::Vector3d& origin) {
    std::vector<Eigen::Vector3d> p;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                p.push_back(origin + d * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
    return RigidBody(p, d, 2500.0);
}

}  // namespace strata

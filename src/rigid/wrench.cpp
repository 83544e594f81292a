// Force and torque accumulation.
#include "src/rigid/wrench.h"

#include "src/common/error.h"

namespace strata {

Wrench ParticleForcesWrench(const RigidBody& body, const std::vector<Eigen::Vector3d>& forces) {
    if (forces.size() != body.size())
        throw Error("rigid body", std::to_string(forces.size()) +
                                      " particle forces for a body of " +
                                      std::to_string(body.size()) + " particles");
    Wrench w;
    for (size_t i = 0; i < forces.size(); ++i) {
        w.force += forces[i];
        w.torque += (body.orientation * body.offsets()[i]).cross(forces[i]);
    }
    return w;
}

Wrench GravityWrench(const RigidBody& body, const Eigen::Vector3d& g) {
    Wrench w;
    w.force = body.mass() * g;
    return w;
}

}  // namespace strata

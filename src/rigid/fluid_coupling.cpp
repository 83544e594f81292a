// FluidCoupling: the water's loads into wrenches, the bodies' poses back to their particles.
#include "src/rigid/fluid_coupling.h"

#include <string>

#include "src/common/error.h"

namespace strata {

namespace {
Vec3 ToVec3(const Eigen::Vector3d& v) { return {float(v.x()), float(v.y()), float(v.z())}; }
}  // namespace

BodyPose MakeBodyPose(const RigidBody& body) {
    const Eigen::Matrix3d r = body.Rotation();
    BodyPose p;
    p.centre = ToVec3(body.centre);
    p.row0 = ToVec3(r.row(0).transpose());
    p.row1 = ToVec3(r.row(1).transpose());
    p.row2 = ToVec3(r.row(2).transpose());
    p.velocity = ToVec3(body.Velocity());
    p.angularVelocity = ToVec3(body.AngularVelocity());
    return p;
}

FluidCoupling::FluidCoupling(Simulation& sim, RigidWorld& world,
                             const std::vector<std::vector<uint32_t>>& particleIds)
    : sim_(sim), world_(world), fluid_(world.size()) {
    if (particleIds.size() != world_.size())
        throw Error("fluid coupling", std::to_string(particleIds.size()) + " particle lists for " +
                                          std::to_string(world_.size()) + " bodies");
    const size_t n = sim_.totalCount();
    std::vector<int32_t> bodyById(n, -1);
    std::vector<Vec4> offsetById(n, Vec4{0.0f, 0.0f, 0.0f, 0.0f});
    for (size_t b = 0; b < particleIds.size(); ++b) {
        const RigidBody& body = world_.body(b);
        if (particleIds[b].size() != body.size())
            throw Error("fluid coupling", "body " + std::to_string(b) + " has " +
                                              std::to_string(body.size()) + " particles but " +
                                              std::to_string(particleIds[b].size()) + " ids");
        for (size_t k = 0; k < body.size(); ++k) {
            const uint32_t id = particleIds[b][k];
            if (id >= n || bodyById[id] >= 0)
                throw Error("fluid coupling", "particle id " + std::to_string(id) +
                                                  " is out of range or in two bodies");
            bodyById[id] = int32_t(b);
            offsetById[id] = MakeVec4(ToVec3(body.offsets()[k]), 0.0f);
        }
    }
    sim_.AttachBodies(bodyById, offsetById, int(world_.size()));
    UploadPoses();
}

void FluidCoupling::UploadPoses() {
    std::vector<BodyPose> poses;
    poses.reserve(world_.size());
    for (size_t b = 0; b < world_.size(); ++b) poses.push_back(MakeBodyPose(world_.body(b)));
    sim_.SetBodyPoses(poses);
}

void FluidCoupling::Step(double timeLimit) {
    sim_.Step(timeLimit);
    const std::vector<BodyLoad> loads = sim_.BodyLoads();
    for (size_t b = 0; b < loads.size(); ++b) {
        fluid_[b].force = {loads[b].force[0], loads[b].force[1], loads[b].force[2]};
        fluid_[b].torque = {loads[b].torque[0], loads[b].torque[1], loads[b].torque[2]};
    }
    world_.Advance(double(sim_.stats().lastDt), fluid_);
    UploadPoses();
}

void FluidCoupling::AdvanceTo(double time, const std::function<bool()>& onStep) {
    while (sim_.time() < time - 1e-9) {
        Step(time);
        if (onStep && !onStep()) break;
    }
}

}  // namespace strata

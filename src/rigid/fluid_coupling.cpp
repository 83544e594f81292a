// FluidCoupling: the water's loads into wrenches, the bodies' poses back to their particles.
#include "src/rigid/fluid_coupling.h"

#include <chrono>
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
    : sim_(sim),
      world_(world),
      bodyById_(sim.totalCount(), -1),
      offsetById_(sim.totalCount(), Vec4{0.0f, 0.0f, 0.0f, 0.0f}) {
    if (world_.size() > 0 || !particleIds.empty()) Attach(particleIds);
}

void FluidCoupling::Attach(const std::vector<std::vector<uint32_t>>& newIds) {
    const size_t first = fluid_.size();
    if (first + newIds.size() != world_.size())
        throw Error("fluid coupling", std::to_string(newIds.size()) + " particle lists for " +
                                          std::to_string(world_.size() - first) + " new bodies");
    const size_t n = bodyById_.size();
    std::vector<uint32_t> ids;  // the new bodies' particles, body after body
    std::vector<int32_t> body;
    std::vector<Vec4> offsets;
    for (size_t k = 0; k < newIds.size(); ++k) {
        const size_t b = first + k;
        const RigidBody& rigid = world_.body(b);
        if (newIds[k].size() != rigid.size())
            throw Error("fluid coupling", "body " + std::to_string(b) + " has " +
                                              std::to_string(rigid.size()) + " particles but " +
                                              std::to_string(newIds[k].size()) + " ids");
        for (size_t p = 0; p < rigid.size(); ++p) {
            const uint32_t id = newIds[k][p];
            if (id >= n || bodyById_[id] >= 0)
                throw Error("fluid coupling", "particle id " + std::to_string(id) +
                                                  " is out of range or in two bodies");
            bodyById_[id] = int32_t(b);
            offsetById_[id] = MakeVec4(ToVec3(rigid.offsets()[p]), 0.0f);
            ids.push_back(id);
            body.push_back(int32_t(b));
            offsets.push_back(offsetById_[id]);
        }
    }
    sim_.AttachBodies(ids, body, offsets, int(world_.size()));
    fluid_.resize(world_.size());
    ids_.insert(ids_.end(), newIds.begin(), newIds.end());
    UploadPoses();
}

void FluidCoupling::Reshape(const std::vector<Cut>& cuts) {
    std::vector<uint32_t> ids;
    std::vector<int32_t> body;
    std::vector<Vec4> offsets;
    for (const auto& [b, keep] : cuts) {
        if (b >= ids_.size() || keep.size() != ids_[b].size())
            throw Error("fluid coupling",
                        "one keep flag per particle of body " + std::to_string(b));
        world_.Reshape(b, keep);
        const bool gone = world_.retired(b);
        std::vector<uint32_t> kept;
        const std::vector<Eigen::Vector3d>& frame = world_.body(b).offsets();
        for (size_t k = 0; k < keep.size(); ++k) {
            const uint32_t id = ids_[b][k];
            const bool stays = keep[k] && !gone;
            bodyById_[id] = stays ? int32_t(b) : -1;
            offsetById_[id] = stays ? MakeVec4(ToVec3(frame[kept.size()]), 0.0f) : Vec4{};
            ids.push_back(id);
            body.push_back(bodyById_[id]);
            offsets.push_back(offsetById_[id]);
            if (stays) kept.push_back(id);
        }
        ids_[b] = std::move(kept);
    }
    if (ids.empty()) return;
    sim_.UpdateBodyParticles(ids, body, offsets);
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
    if (fluid_.empty()) return;  // no body yet
    const auto start = std::chrono::steady_clock::now();
    const std::vector<BodyLoad> loads = sim_.BodyLoads();
    for (size_t b = 0; b < loads.size(); ++b) {
        fluid_[b].force = {loads[b].force[0], loads[b].force[1], loads[b].force[2]};
        fluid_[b].torque = {loads[b].torque[0], loads[b].torque[1], loads[b].torque[2]};
    }
    world_.Advance(double(sim_.stats().lastDt), fluid_);
    UploadPoses();
    bodySeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void FluidCoupling::AdvanceTo(double time, const std::function<bool()>& onStep) {
    while (sim_.time() < time - 1e-9) {
        Step(time);
        if (onStep && !onStep()) break;
    }
}

}  // namespace strata

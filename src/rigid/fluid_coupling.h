// FluidCoupling: two-way coupling of a RigidWorld's bodies with a Simulation's water.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "cuda/simulation.h"
#include "src/rigid/rigid_world.h"

namespace strata {

/// Explicit (staggered) coupling, Akinci et al. 2012 Sec. 5: each step the water's step
/// computes its force on every body particle (cuda/body_coupling.h) with the bodies where the
/// last step left them; those forces make one wrench per body, held over the step while
/// RigidWorld advances the body by the same dt (gravity and ground contact at every sub-step);
/// the new poses and velocities go back to the body particles before the next step.
class FluidCoupling {
  public:
    /// particleIds[b][k]: creation id in `sim` of particle k of world body b, in the order of
    /// the points the body was built from (its offsets()). Attaches the bodies to `sim` and
    /// places their particles at the bodies' poses. Both references must outlive this. A world
    /// without bodies yet is coupled too (no ids): bodies come later through Attach.
    /// Throws strata::Error as Simulation::AttachBodies does, or for ids that do not match.
    FluidCoupling(Simulation& sim, RigidWorld& world,
                  const std::vector<std::vector<uint32_t>>& particleIds);
    /// Attaches the bodies added to the world since the last attachment: newIds[k] holds the
    /// creation ids of the first of them plus k, as in the constructor. Throws as it does.
    void Attach(const std::vector<std::vector<uint32_t>>& newIds);
    /// Each body b of `cuts` without its particles whose keep flag (in the body's particle
    /// order) is 0, those dissolved: RigidWorld::Reshape, the kept particles' offsets in its new
    /// frame and the rest out of every body in `sim` (one update for all), the poses uploaded
    /// again. Throws as RigidWorld::Reshape.
    struct Cut {
        size_t body;
        std::vector<uint8_t> keep;
    };
    void Reshape(const std::vector<Cut>& cuts);
    /// Creation ids of body b's particles, in its particle order (offsets()).
    const std::vector<uint32_t>& particleIds(size_t b) const { return ids_[b]; }
    /// One water step, then the bodies over the same dt.
    void Step(double timeLimit = 1e30);
    /// Steps until `time`; `onStep` (may be empty) is called after each and may return false.
    void AdvanceTo(double time, const std::function<bool()>& onStep = {});
    /// The water's wrench on each body in the last step (about its centre then).
    const std::vector<Wrench>& fluidWrenches() const { return fluid_; }
    /// Wall-clock seconds spent on the bodies so far: their loads, their motion, their poses.
    double bodySeconds() const { return bodySeconds_; }

  private:
    void UploadPoses();

    Simulation& sim_;
    RigidWorld& world_;
    std::vector<Wrench> fluid_;
    double bodySeconds_ = 0.0;
    std::vector<int32_t> bodyById_;           ///< by creation id: the world body, -1 for none
    std::vector<Vec4> offsetById_;            ///< by creation id: the offset in its body's frame
    std::vector<std::vector<uint32_t>> ids_;  ///< per body: its particles' ids, in body order
};

/// A body's pose for the particle core: its centre, rotation, velocity and angular velocity.
BodyPose MakeBodyPose(const RigidBody& body);

}  // namespace strata

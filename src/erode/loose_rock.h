// LooseRock: rock an erode run cuts loose, moved as rigid bodies in its water (issue 16).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "cuda/simulation.h"
#include "src/rigid/contact_surface.h"
#include "src/rigid/fluid_coupling.h"
#include "src/rigid/rigid_world.h"
#include "src/rigid/voxel_ground.h"
#include "src/scene/scene_builder.h"

namespace strata {

/// Coulomb friction of a loose piece on the terrain: rock on rock (Byerlee 1978 gives 0.6-0.85
/// for rough faces; rigid-fall's 0.6).
constexpr double kRockFriction = 0.6;
/// A body's path is sampled every kTrackInterval of simulated time (s), and when it comes loose
/// and at the end of the run.
constexpr double kTrackInterval = 0.05;
/// A body is at rest from the time after which none of its points is farther than
/// kRestTolerance spacings from where it ends, provided that lasts kRestWindow (s) or more:
/// creeping at d / 10 per kRestWindow is still moving, contact chatter of a micron is not.
constexpr double kRestTolerance = 0.1;
/// A body sleeps (RigidWorld's SleepRule) once its fastest point has moved slower than
/// kSleepSpeed spacings per second for kSleepTime (s) while touching something: it would need
/// two seconds to move kRestTolerance. It wakes when its ground could no longer hold it under
/// the water's wrench (SleepRule), resting on another body when that wrench changes by
/// kWakeLoad of its weight, when rock within a spacing of it goes, or a moving body nears.
constexpr double kSleepSpeed = 0.05;
constexpr double kSleepTime = 0.5;
constexpr double kWakeLoad = 0.05;
constexpr double kRestWindow = 1.0;

/// Where a body was at one time: its centre of mass (local m) and orientation.
struct TrackPose {
    double time = 0.0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// The time from which every pose of `track` (in time order) lies within `tolerance` (m) of its
/// last pose, counting a turn by `radius` (the farthest point from the centre): |c - c_end| +
/// angle(q, q_end) radius <= tolerance. The first pose's time when all do.
double SettledSince(const std::vector<TrackPose>& track, double radius, double tolerance);

/// One piece of rock that came loose, as it ended.
struct LooseBody {
    double releasedAt = 0.0;                           ///< simulated time it came loose (s)
    size_t particles = 0;                              ///< rock particles it came loose with
    size_t remaining = 0;                              ///< of them, not dissolved since
    double volume = 0.0;                               ///< their volume (m^3)
    Eigen::Vector3d start = Eigen::Vector3d::Zero();   ///< centre of mass when it came loose
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< centre of mass now (local m)
    double rotation = 0.0;                             ///< angle turned since (rad)
    double speed = 0.0;                                ///< speed of its centre now (m/s)
    /// Since when it has been at rest (s; kRestTolerance, kRestWindow): later than the end of
    /// the run minus kRestWindow when it is still moving.
    double restingSince = 0.0;
    double deepest = 0.0;          ///< deepest penetration into the ground at any sub-step (m)
    std::vector<TrackPose> track;  ///< its path from when it came loose to the end of the run
};

/// The run summary's lines on the bodies: one per body (when it came loose, its volume, where
/// it started and ended, how far it fell and turned, its speed at the end of the run at time
/// `end` and since when it has been at rest), the largest 20 when there are more, and a total.
std::string LooseBodiesText(const std::vector<LooseBody>& bodies, double end);

/// The bodies' paths as CSV rows: body (1-based, as in the summary), time (s), centre x, y, z
/// (local m, as the summary's centres) and orientation quaternion w, x, y, z.
std::vector<std::vector<double>> BodyTrackRows(const std::vector<LooseBody>& bodies);
constexpr const char* kBodyTrackHeader = "body,time_s,x_m,y_m,z_m,qw,qx,qy,qz";

/// The rock the loose pieces land on and lean against, as voxels of the rock lattice: every
/// voxel below the terrain surface (sampled or not: rock out of the water's reach stays, still)
/// but those whose particle is no rock left (`rockLeft`, by creation id, as
/// Simulation::RockLeftById gives it) or belongs to a body
/// (`bodyOf` >= 0).
/// Beside the lattice and below it the VoxelGround is solid: no piece leaves the domain.
std::unique_ptr<VoxelGround> TerrainGround(const RockLattice& lattice,
                                           const std::vector<uint8_t>& rockLeft,
                                           const std::vector<int32_t>& bodyOf);

/// Couples an erode run's Simulation to a rigid world of the rock it cuts loose. Every
/// kLabelEvery steps in which rock dissolved, the rock's components are labelled
/// (Simulation::LabelRock); each piece joined to neither the fixed rock nor the walls that is
/// not a body yet becomes one (density `density`, Coulomb friction `friction` on the ground),
/// on TerrainGround, which is brought up to date at every such labelling while bodies exist. A
/// body keeps the particles it came loose with and keeps dissolving; a body that dissolves in
/// two stays one body.
/// Wall seconds of the labelling passes, by part (the run summary prints them).
struct LabelCost {
    int labellings = 0;
    double components = 0.0;   ///< the rock's components (on the run's device)
    double update = 0.0;       ///< which rock is left, the ground cleared, the bodies reshaped
    double groundBuild = 0.0;  ///< of `update`: the voxel ground built whole, at the first body
    double pieces = 0.0;       ///< new pieces made bodies and attached to the water
    double Total() const { return components + update + pieces; }
};

/// The bodies' motion by counts: contact sub-steps taken, times a body fell asleep and woke.
struct BodyActivity {
    long substeps = 0, sleeps = 0, wakes = 0;
};

class LooseRock {
  public:
    static constexpr int kLabelEvery = 10;
    /// `sim` was built from `scene`; both must outlive this.
    /// With `sleep`, pieces at rest sleep (kSleepSpeed, kSleepTime, kWakeLoad).
    LooseRock(Simulation& sim, const BuiltScene& scene, double density, double friction,
              bool sleep);
    /// One water step, the bodies over the same dt, and the look for new pieces when due.
    void Step(double timeLimit);
    size_t bodyCount() const { return world_.size(); }
    /// Every body as it is in `now` (the simulation's Snapshot), in the order they came loose.
    std::vector<LooseBody> Bodies(const HostParticles& now) const;
    /// Wall-clock seconds the bodies cost: their motion and coupling, and the labelling of the
    /// rock with the ground's updates.
    double bodySeconds() const { return coupling_.bodySeconds(); }
    const LabelCost& labelCost() const { return labelCost_; }
    BodyActivity activity() const { return {world_.substeps(), world_.sleeps(), world_.wakes()}; }

  private:
    /// New pieces into bodies (the rock just labelled), and the ground as it is now. After the
    /// first call its cost is that of the rock dissolved since and of the bodies, not of the
    /// scene.
    void Update(bool newPieces);
    /// The first `bodies` bodies that lost particles (`gone`: dissolved since the last update)
    /// without them: their mass, centre and inertia follow the rock they still hold
    /// (FluidCoupling::Reshape); a body dissolved away is retired.
    void ReshapeBodies(const std::vector<uint32_t>& gone, int32_t bodies);
    /// ground_ brought up to left_: built on the first call, then cleared where the rock of
    /// `changed` (creation ids, ascending) went.
    void UpdateGround(const std::vector<uint32_t>& changed);

    Simulation& sim_;
    const BuiltScene& scene_;
    double density_, friction_;
    RigidWorld world_;
    FluidCoupling coupling_;
    std::vector<int32_t> bodyOf_;  ///< by creation id: the body of a particle, -1 for none
    /// By creation id: the rock still there (Simulation::RockLeftById at the first update,
    /// then kept by RockGoneById).
    std::vector<uint8_t> left_;
    /// The terrain ground (owned by world_; null until the first body): built whole once, then
    /// cleared where rock dissolved or came loose. A full build costs the whole lattice (37 M
    /// voxels for the Jacksboro tile at 30 m, seconds), every labelling.
    VoxelGround* ground_ = nullptr;
    /// By creation id: the particle's voxel is solid in ground_.
    std::vector<uint8_t> inGround_;
    std::vector<LooseBody> released_;
    std::vector<Eigen::Quaterniond> startOrientation_;
    std::vector<std::vector<TrackPose>> tracks_;  ///< per body: its path so far
    double nextSample_ = 0.0;                     ///< when the paths are sampled next (s)
    int bodyLabels_ = 0;                          ///< bodies the last labelling found
    LabelCost labelCost_;
};

}  // namespace strata

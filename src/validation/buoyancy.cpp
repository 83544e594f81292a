// buoyancy: a raft of density 500 released off its waterline settles at the Archimedes draft; a
// cube of density 2500 sinks to the floor and stays there (two-way coupling, FluidCoupling).
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "src/common/csv_file.h"
#include "src/rigid/fluid_coupling.h"
#include "src/validation/body_tank_scene.h"
#include "src/validation/hard_cases.h"
#include "src/validation/validation.h"

namespace strata {

namespace {

constexpr double kG = 9.81;
constexpr float kDepth = 0.5f;     // m of still water
constexpr float kTank = 1.0f;      // m: the tank is kTank x kTank
constexpr double kLight = 500.0;   // kg/m^3, the raft
constexpr double kHeavy = 2500.0;  // kg/m^3, sandstone
constexpr double kDraftTolerance = 0.05;
constexpr double kFloatTime = 4.0;   // s
constexpr double kMeanWindow = 1.0;  // s: the draft is averaged over the run's last second
constexpr double kSinkTime = 1.5;    // s

/// The raft, 0.4 x 0.4 x 0.25 m (10 x 10 x 6 spacings at 12 particles per 0.5 m, 6 x 6 x 4 at
/// 8): a box of specific gravity s floats upright only if its width over its height exceeds
/// sqrt(6 s (1 - s)) (metacentric height above 0: 1.22 at s = 1/2); a cube of s = 1/2 rolls
/// onto an edge, as one did here (tilting at 0.04 rad/s after 2.5 s).
constexpr float kRaftWidth = 0.4f, kRaftHeight = 0.25f;
/// Released this far (in spacings, before the lattice's snap) above its Archimedes draft.
constexpr float kRaftLift = 1.0f;
constexpr float kCube = 0.1875f;  ///< the heavy cube's edge (m)

/// One body in the middle of the tank: a box `width` x `width` x `height` m, its bottom `bottom` m
/// up (corners snapped to the lattice by MakeBodyTankScene).
struct TankBody {
    BodyTankScene scene;
    std::unique_ptr<Simulation> sim;
    std::unique_ptr<RigidWorld> world;
    std::unique_ptr<FluidCoupling> coupling;
    double area = 0.0, height = 0.0;  ///< the body's footprint (m^2) and height (m)
};

std::unique_ptr<TankBody> MakeTankBody(int res, float width, float height, float bottom,
                                       double density, Backend backend) {
    auto t = std::make_unique<TankBody>();
    const float lo = 0.5f * (kTank - width);
    const Box box{{lo, lo, bottom}, {lo + width, lo + width, bottom + height}};
    t->scene = MakeBodyTankScene(kTank, kTank, kDepth, res, {box}, backend);
    const BodyTankScene& s = t->scene;
    std::vector<Eigen::Vector3d> points;
    for (uint32_t id : s.boxIds[0]) {
        const Vec4& x = s.particles.pos[id];
        points.emplace_back(x.x, x.y, x.z);
    }
    const RigidBody body(points, s.spacing, density);
    t->world =
        std::make_unique<RigidWorld>(std::make_unique<FloorPlane>(0.0), Eigen::Vector3d(0, 0, -kG));
    t->world->Add(body, DesignContact(body, 1.0, kG, 0.6));
    t->sim = std::make_unique<Simulation>(s.config, s.particles);
    t->coupling = std::make_unique<FluidCoupling>(*t->sim, *t->world, s.boxIds);
    const Box& b = s.boxes[0];
    t->area = double(b.hi.x - b.lo.x) * double(b.hi.y - b.lo.y);
    t->height = double(b.hi.z - b.lo.z);
    return t;
}

/// The draft of a floating box whose bottom is at zb: the water level less zb. The level is the
/// water's: its lattice volume N d^3 plus the body's submerged volume A_b D over the tank's area
/// (a mass coordinate, exact at the start), lowered by the water's Tait compression under its
/// own weight, strain g y / c0^2 at depth y, g H^2 / (2 c0^2) over the column (0.25 % at c0 = 10
/// sqrt(2 g H)). Solved by fixed-point iteration (A_b / A_t < 1/5: converged in a few).
double Draft(const TankBody& t, double zb) {
    const BodyTankScene& s = t.scene;
    const double d = s.spacing, c0 = s.config.sph.soundSpeed;
    const double water = double(s.fluidCount) * d * d * d, tankArea = double(kTank) * kTank;
    double draft = 0.0;
    for (int k = 0; k < 20; ++k) {
        const double mass = (water + t.area * std::clamp(draft, 0.0, t.height)) / tankArea;
        draft = mass * (1.0 - kG * mass / (2.0 * c0 * c0)) - zb;
    }
    return draft;
}

/// The height of a body's lowest particle face (m): its bottom, tilted or not.
double LowestFace(const RigidBody& b) {
    double z = 1e30;
    for (size_t i = 0; i < b.size(); ++i) z = std::min(z, b.ParticlePosition(i).z());
    return z - 0.5 * b.spacing();
}

struct FloatRecord {
    std::vector<std::vector<double>> rows;  ///< time, bottom z, draft, vertical speed, tilt
    double archimedes = 0.0;                ///< draft rho_b / rho_w h (m)
    double meanDraft = 0.0;                 ///< over the last kMeanWindow (m)
    double restTime = 0.0;                  ///< from then on the draft stays within kDraftTolerance
    double maxTilt = 0.0;                   ///< rad, the raft's axis from vertical, at any sample
    double lastSpeed = 0.0;                 ///< largest |v_z| over the last kMeanWindow (m/s)
    size_t particles = 0, bodyParticles = 0;
    double spacing = 0.0;
    double width = 0.0, height = 0.0, start = 0.0;  ///< the raft as snapped; its first draft
};

FloatRecord RunFloat(int res, Backend backend) {
    const float d = kDepth / float(res);
    const float bottom = kDepth - float(kLight / 1000.0) * kRaftHeight + kRaftLift * d;
    std::unique_ptr<TankBody> t =
        MakeTankBody(res, kRaftWidth, kRaftHeight, bottom, kLight, backend);
    FloatRecord f;
    const double archimedes = kLight / double(t->scene.config.sph.restDensity) * t->height;
    f.archimedes = archimedes;
    f.spacing = d;
    f.particles = t->scene.particles.size();
    f.bodyParticles = t->scene.boxIds[0].size();
    const RigidBody& b = t->world->body(0);
    f.width = std::sqrt(t->area);
    f.height = t->height;
    // The body axis that starts vertical (the body frame is the principal frame, its axes'
    // order and signs the eigen solver's); the raft's bottom is measured below its centre along
    // it, the mean depth of its bottom face however it tilts.
    const Eigen::Vector3d axis = b.orientation.conjugate() * Eigen::Vector3d::UnitZ();
    f.start = Draft(*t, b.centre.z() - 0.5 * t->height);
    double nextSample = 0.0;
    t->coupling->AdvanceTo(kFloatTime, [&] {
        const double time = t->sim->time();
        if (time + 1e-9 < nextSample) return true;
        nextSample += 0.01;
        const double up = (b.orientation * axis).z();
        const double zb = b.centre.z() - 0.5 * t->height * up;
        const double tilt = std::acos(std::clamp(up, -1.0, 1.0));
        f.rows.push_back({time, zb, Draft(*t, zb), b.Velocity().z(), tilt});
        f.maxTilt = std::max(f.maxTilt, tilt);
        return true;
    });
    double sum = 0.0;
    int n = 0;
    for (const std::vector<double>& r : f.rows) {
        if (r[0] < kFloatTime - kMeanWindow) continue;
        sum += r[2];
        ++n;
        f.lastSpeed = std::max(f.lastSpeed, std::fabs(r[3]));
    }
    f.meanDraft = sum / double(std::max(n, 1));
    f.restTime = kFloatTime;
    for (size_t k = f.rows.size();
         k-- > 0 && std::fabs(f.rows[k][2] - archimedes) <= kDraftTolerance * archimedes;)
        f.restTime = f.rows[k][0];
    return f;
}

struct SinkRecord {
    double landed = -1.0;       ///< first time the cube's bottom is within d / 10 of the floor
    double highestAfter = 0.0;  ///< its bottom's highest point after that (m)
    double density = kHeavy;
};

SinkRecord RunSink(int res, Backend backend) {
    const float d = kDepth / float(res);
    const float bottom = 0.5f * (kDepth - kCube);
    std::unique_ptr<TankBody> t = MakeTankBody(res, kCube, kCube, bottom, kHeavy, backend);
    const RigidBody& b = t->world->body(0);
    SinkRecord s;
    t->coupling->AdvanceTo(kSinkTime, [&] {
        const double zb = LowestFace(b);
        if (s.landed < 0.0 && zb < 0.1 * d) s.landed = t->sim->time();
        if (s.landed >= 0.0) s.highestAfter = std::max(s.highestAfter, zb);
        return true;
    });
    return s;
}

}  // namespace

ValidationResult RunBuoyancy(const ValidationOptions& options) {
    const int res = options.resolution > 0 ? options.resolution : 12;
    const FloatRecord f = RunFloat(res, options.backend);
    const SinkRecord s = RunSink(res, options.backend);
    const double d = f.spacing;
    const double error = std::fabs(f.meanDraft - f.archimedes) / f.archimedes;
    const bool sank = s.landed > 0.0 && s.highestAfter < 0.25 * d;
    const bool rests = f.restTime <= kFloatTime - kMeanWindow;

    ValidationResult r;
    r.name = "buoyancy";
    r.metric = "draft_error";
    r.value = error;
    r.target = "<= 0.05, at rest within it for the last second; the heavy cube on the floor";
    r.pass = error <= kDraftTolerance && rests && sank;
    r.figures = {{"draft_error", error},
                 {"draft_over_d", f.meanDraft / d},
                 {"archimedes_over_d", f.archimedes / d},
                 {"rest_time", f.restTime},
                 {"last_speed", f.lastSpeed},
                 {"max_tilt", f.maxTilt},
                 {"heavy_landed", s.landed},
                 {"heavy_highest_after_over_d", s.highestAfter / d}};
    std::ostringstream t;
    t << "buoyancy: " << kTank << " x " << kTank << " m tank, " << kDepth
      << " m of still water, d = " << d << " m (" << f.particles
      << " particles), nu = nu_b = " << kHardCaseViscosity << " m^2/s\n";
    t << "  raft " << f.width << " x " << f.width << " x " << f.height << " m (" << f.bodyParticles
      << " particles), " << kLight << " kg/m^3, released at draft " << f.start / d
      << " d, its Archimedes draft " << f.archimedes / d << " d\n";
    t << "  mean draft over t = " << kFloatTime - kMeanWindow << "-" << kFloatTime
      << " s: " << f.meanDraft / d << " d, error " << 100.0 * error << " % (within "
      << 100.0 * kDraftTolerance << " % from t = " << f.restTime << " s); |v_z| <= " << f.lastSpeed
      << " m/s then; tilt at most " << f.maxTilt << " rad\n";
    t << "  cube " << kCube << " m, " << s.density
      << " kg/m^3, released mid-depth: on the floor at t = " << s.landed << " s, bottom at most "
      << s.highestAfter / d << " d up after (of " << kSinkTime << " s)\n";
    r.table = t.str();
    if (!options.csvPath.empty())
        WriteCsv(options.csvPath, "time_s,bottom_z_m,draft_m,velocity_z_m_s,tilt_rad", f.rows);
    return r;
}

}  // namespace strata

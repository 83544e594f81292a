// LooseRock: labelling the rock as it dissolves, the pieces cut loose into rigid bodies.
#include "src/erode/loose_rock.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "cuda/rock_components.h"

namespace strata {

namespace {
Eigen::Vector3d At(const Vec4& p) { return {p.x, p.y, p.z}; }

double SecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Rock that is still there: solid, not dissolved.
bool Solid(const HostParticles& p, size_t id) {
    return KindOf(p.pos[id]) == int(ParticleKind::Solute) && p.dissolvedAt[id] < 0.0f;
}
}  // namespace

std::string LooseBodiesText(const std::vector<LooseBody>& bodies, double end) {
    std::vector<size_t> order(bodies.size());
    for (size_t b = 0; b < order.size(); ++b) order[b] = b;
    // The largest first, ties in the order they came loose.
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return bodies[a].particles > bodies[b].particles; });
    constexpr size_t kListed = 20;
    std::ostringstream s;
    s.setf(std::ios::fixed);
    double volume = 0.0, fallen = 0.0;
    for (const LooseBody& b : bodies) {
        volume += b.volume;
        fallen = std::max(fallen, b.start.z() - b.centre.z());
    }
    s.precision(3);
    s << "rigid bodies: " << bodies.size() << " piece(s) moved, " << volume
      << " m^3; the farthest fell " << fallen << " m\n";
    for (size_t k = 0; k < std::min(order.size(), kListed); ++k) {
        const LooseBody& b = bodies[order[k]];
        const Eigen::Vector3d move = b.centre - b.start;
        s.precision(3);
        s << "  body " << order[k] + 1 << ": " << b.volume << " m^3 (" << b.particles
          << " particles, " << b.remaining << " left), loose at t = " << b.releasedAt
          << " s; centre (" << b.start.x() << ", " << b.start.y() << ", " << b.start.z() << ") -> ("
          << b.centre.x() << ", " << b.centre.y() << ", " << b.centre.z() << ") m: fell "
          << -move.z() << " m, moved " << move.head<2>().norm() << " m across, turned "
          << b.rotation * 180.0 / M_PI << " deg; speed " << b.speed << " m/s, ";
        if (b.restingSince <= end - kRestWindow + 1e-9)
            s << "at rest since t = " << b.restingSince << " s\n";
        else
            s << "still moving (a point moved more than " << kRestTolerance
              << " spacings in the last " << kRestWindow << " s)\n";
    }
    if (order.size() > kListed) s << "  (" << order.size() - kListed << " smaller not listed)\n";
    return s.str();
}

double SettledSince(const std::vector<TrackPose>& track, double radius, double tolerance) {
    if (track.empty()) return 0.0;
    const TrackPose& last = track.back();
    for (size_t k = track.size() - 1; k-- > 0;) {
        const double off = (track[k].centre - last.centre).norm() +
                           track[k].orientation.angularDistance(last.orientation) * radius;
        if (off > tolerance) return track[k + 1].time;
    }
    return track.front().time;
}

std::vector<std::vector<double>> BodyTrackRows(const std::vector<LooseBody>& bodies) {
    std::vector<std::vector<double>> rows;
    for (size_t b = 0; b < bodies.size(); ++b)
        for (const TrackPose& p : bodies[b].track)
            rows.push_back({double(b + 1), p.time, p.centre.x(), p.centre.y(), p.centre.z(),
                            p.orientation.w(), p.orientation.x(), p.orientation.y(),
                            p.orientation.z()});
    return rows;
}

std::unique_ptr<VoxelGround> TerrainGround(const RockLattice& L,
                                           const std::vector<uint8_t>& rockLeft,
                                           const std::vector<int32_t>& bodyOf) {
    std::vector<uint8_t> solid(size_t(L.nx) * L.ny * L.nz, 0);
    for (int k = 0; k < L.nz; ++k)
        for (int j = 0; j < L.ny; ++j)
            for (int i = 0; i < L.nx; ++i) solid[L.Voxel(i, j, k)] = L.Rock(i, j, k) ? 1 : 0;
    for (size_t id = 0; id < rockLeft.size() && id < L.voxelOfParticle.size(); ++id) {
        const int v = L.voxelOfParticle[id];
        if (v >= 0 && (!rockLeft[id] || (id < bodyOf.size() && bodyOf[id] >= 0)))
            solid[size_t(v)] = 0;
    }
    return std::make_unique<VoxelGround>(L.nx, L.ny, L.nz, 0.0, 0.0, L.zLow, L.spacing,
                                         std::move(solid));
}

LooseRock::LooseRock(Simulation& sim, const BuiltScene& scene, double density, double friction,
                     bool sleep)
    : sim_(sim),
      scene_(scene),
      density_(density),
      friction_(friction),
      world_(std::make_unique<FloorPlane>(scene.lattice.zLow),
             Eigen::Vector3d(sim.config().sph.gravity.x, sim.config().sph.gravity.y,
                             sim.config().sph.gravity.z)),
      coupling_(sim, world_, {}),
      bodyOf_(sim.totalCount(), -1) {
    // A piece at rest sleeps (no contact sub-steps, which dominate a GPU run once one lies on
    // the seabed): its fastest point below kSleepSpeed spacings per second for kSleepTime.
    const double d = scene.lattice.spacing;
    if (sleep) world_.SetSleep({kSleepSpeed * d, kSleepTime, kWakeLoad});
}

void LooseRock::Step(double timeLimit) {
    coupling_.Step(timeLimit);
    if (sim_.time() >= nextSample_ - 1e-9) {
        for (size_t b = 0; b < world_.size(); ++b) {
            const RigidBody& body = world_.body(b);
            tracks_[b].push_back({sim_.time(), body.centre, body.orientation});
        }
        nextSample_ = sim_.time() + kTrackInterval;
    }
    // By the run's step count, so a run resumed from a checkpoint labels at the same steps.
    if (sim_.stats().steps % kLabelEvery != 0 || !sim_.RockDissolvedSinceLabel()) return;
    const auto start = std::chrono::steady_clock::now();
    const RockComponentCounts counts = sim_.LabelRock();
    labelCost_.components += SecondsSince(start);
    ++labelCost_.labellings;
    // A piece comes loose only where the bodies grew in number (a body dissolving in two also
    // adds one: then nothing is new); the ground changes whenever rock dissolved.
    const bool more = counts.bodies > bodyLabels_;
    bodyLabels_ = counts.bodies;
    if (more || world_.size() > 0) Update(more);
}

void LooseRock::Update(bool newPieces) {
    const auto start = std::chrono::steady_clock::now();
    // Which rock is left, by creation id: one byte per particle at the first update, then only
    // the ids of the rock dissolved since. (A river labels every 10 steps; the whole scene each
    // time, with a snapshot of the state at every new piece, cost the Jacksboro river at 14 m
    // half of its 168 s on an H200, session 17.)
    std::vector<uint32_t> gone;
    if (left_.empty()) {
        left_ = sim_.RockLeftById();
    } else {
        gone = sim_.RockGoneById();
        for (const uint32_t id : gone) left_[id] = 0;
    }
    // Pieces none of whose particles is a body's yet, in label order (deterministic); only the
    // body particles leave the device.
    std::map<uint32_t, std::vector<uint32_t>> pieces;
    if (newPieces) {
        const RockBodyMembers members = sim_.RockBodyMembersById();
        for (size_t k = 0; k < members.ids.size(); ++k) {
            const uint32_t id = members.ids[k];
            if (bodyOf_[id] < 0 && left_[id]) pieces[members.labels[k]].push_back(id);
        }
    }
    std::vector<uint32_t> changed = gone;  // rock the ground may lose: dissolved or come loose
    int32_t next = int32_t(world_.size());
    for (const auto& [label, ids] : pieces) {
        for (uint32_t id : ids) bodyOf_[id] = next;
        changed.insert(changed.end(), ids.begin(), ids.end());
        ++next;
    }
    std::sort(changed.begin(), changed.end());
    UpdateGround(changed);
    ReshapeBodies(gone, int32_t(world_.size()));
    labelCost_.update += SecondsSince(start);
    if (pieces.empty()) return;
    const auto piecesStart = std::chrono::steady_clock::now();
    const double lowest = ground_->LowestHeight();  // the lowest ground any piece could fall to
    const SphParams& sph = sim_.config().sph;
    const double g =
        std::sqrt(double(sph.gravity.x) * sph.gravity.x + double(sph.gravity.y) * sph.gravity.y +
                  double(sph.gravity.z) * sph.gravity.z);
    const double d = scene_.lattice.spacing;
    std::vector<uint32_t> allIds;  // every new piece's particles, piece after piece
    for (const auto& [label, ids] : pieces) allIds.insert(allIds.end(), ids.begin(), ids.end());
    const std::vector<Vec4> at = sim_.PositionsById(allIds);
    size_t cursor = 0;
    std::vector<std::vector<uint32_t>> newIds;
    for (const auto& [label, ids] : pieces) {
        std::vector<Eigen::Vector3d> points;
        points.reserve(ids.size());
        for (size_t k = 0; k < ids.size(); ++k) points.push_back(At(at[cursor++]));
        RigidBody body(points, d, density_);
        // The fastest a piece lands at: a free fall from its bottom to the lowest ground, or the
        // water's largest expected speed (c0 / 10), whichever is larger (DesignContact stops it
        // within d / 4).
        double bottom = INFINITY;
        for (const Eigen::Vector3d& x : points) bottom = std::min(bottom, x.z() - 0.5 * d);
        const double fall = std::sqrt(2.0 * g * std::max(bottom - lowest, d));
        const double impact = std::max(fall, 0.1 * double(sph.soundSpeed));
        const ContactParams contact = DesignContact(body, impact, g, friction_);
        LooseBody record;
        record.releasedAt = sim_.time();
        record.particles = ids.size();
        record.volume = double(ids.size()) * d * d * d;
        record.start = body.centre;
        released_.push_back(record);
        startOrientation_.push_back(body.orientation);
        tracks_.push_back({{sim_.time(), body.centre, body.orientation}});
        world_.Add(std::move(body), contact);
        newIds.push_back(ids);
    }
    coupling_.Attach(newIds);
    labelCost_.pieces += SecondsSince(piecesStart);
}

void LooseRock::ReshapeBodies(const std::vector<uint32_t>& gone, int32_t bodies) {
    std::vector<int32_t> touched;  // the bodies that lost rock, ascending
    for (const uint32_t id : gone)
        if (bodyOf_[id] >= 0 && bodyOf_[id] < bodies) touched.push_back(bodyOf_[id]);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    std::vector<FluidCoupling::Cut> cuts;
    std::vector<TrackPose> before;  // each cut body's centre and frame before it
    for (const int32_t b : touched) {
        if (world_.retired(size_t(b))) continue;
        const std::vector<uint32_t>& ids = coupling_.particleIds(size_t(b));
        std::vector<uint8_t> keep(ids.size());
        for (size_t k = 0; k < ids.size(); ++k) keep[k] = left_[ids[k]];
        if (std::all_of(keep.begin(), keep.end(), [](uint8_t k) { return k != 0; })) continue;
        cuts.push_back({size_t(b), std::move(keep)});
        const RigidBody& body = world_.body(size_t(b));
        before.push_back({sim_.time(), body.centre, body.orientation});
    }
    if (cuts.empty()) return;
    coupling_.Reshape(cuts);
    for (size_t c = 0; c < cuts.size(); ++c) {
        const size_t b = cuts[c].body;
        if (world_.retired(b)) continue;
        // The path so far, re-expressed for the new body's centre and frame: at every pose the
        // new centre lay at c + q delta (delta: its offset in the old frame), the new frame at
        // q B (B: the old frame to the new), so the turn and the rest are measured on one frame.
        const RigidBody& after = world_.body(b);
        const Eigen::Vector3d delta =
            before[c].orientation.conjugate() * (after.centre - before[c].centre);
        const Eigen::Quaterniond frame = before[c].orientation.conjugate() * after.orientation;
        for (TrackPose& pose : tracks_[b]) {
            pose.centre += pose.orientation * delta;
            pose.orientation = (pose.orientation * frame).normalized();
        }
        startOrientation_[b] = (startOrientation_[b] * frame).normalized();
        released_[b].start = tracks_[b].front().centre;
    }
}

void LooseRock::UpdateGround(const std::vector<uint32_t>& changed) {
    const std::vector<int32_t>& voxelOf = scene_.lattice.voxelOfParticle;
    auto solidInGround = [&](size_t id) {
        return voxelOf[id] >= 0 && left_[id] && !(id < bodyOf_.size() && bodyOf_[id] >= 0);
    };
    const size_t n = std::min(left_.size(), voxelOf.size());
    if (!ground_) {
        const auto start = std::chrono::steady_clock::now();
        std::unique_ptr<VoxelGround> ground = TerrainGround(scene_.lattice, left_, bodyOf_);
        ground_ = ground.get();
        world_.SetGround(std::move(ground));
        inGround_.assign(n, 0);
        for (size_t id = 0; id < n; ++id) inGround_[id] = solidInGround(id);
        labelCost_.groundBuild += SecondsSince(start);
        return;
    }
    std::vector<size_t> cleared;  // voxels whose rock dissolved or came loose since
    for (const uint32_t id : changed)
        if (id < n && inGround_[id] && !solidInGround(id)) {
            inGround_[id] = 0;
            cleared.push_back(size_t(voxelOf[id]));
        }
    ground_->Clear(cleared);
    // A body asleep on rock that went wakes (its support may be gone).
    if (cleared.empty()) return;
    std::vector<Eigen::Vector3d> centres;
    centres.reserve(cleared.size());
    for (const size_t v : cleared) centres.push_back(ground_->Centre(v));
    world_.WakeNear(centres, scene_.lattice.spacing);
}

std::vector<LooseBody> LooseRock::Bodies(const HostParticles& now) const {
    std::vector<LooseBody> out = released_;
    for (size_t id = 0; id < bodyOf_.size() && id < now.size(); ++id)
        if (bodyOf_[id] >= 0 && Solid(now, id)) ++out[size_t(bodyOf_[id])].remaining;
    for (size_t b = 0; b < out.size(); ++b) {
        const RigidBody& body = world_.body(b);
        out[b].centre = body.centre;
        out[b].rotation = body.orientation.angularDistance(startOrientation_[b]);
        out[b].speed = body.Velocity().norm();
        out[b].deepest = world_.deepestPenetration(b);
        out[b].track = tracks_[b];
        if (out[b].track.back().time < sim_.time())
            out[b].track.push_back({sim_.time(), body.centre, body.orientation});
        out[b].restingSince =
            SettledSince(out[b].track, body.radius(), kRestTolerance * scene_.lattice.spacing);
    }
    return out;
}

}  // namespace strata

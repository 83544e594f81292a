// EngineImpl<Exec>: the step pipeline, shared by the CPU (OpenMP) and CUDA backends. Exec
// supplies parallel-for, a stable key sort, a max-reduction and fills; everything else is here.
#pragma once

#include <algorithm>
#include <iterator>
#include <string>
#include <utility>

#include "../src/common/error.h"
#include "body_coupling.h"
#include "device_buffer.h"
#include "dfsph_functions.h"
#include "engine.h"
#include "rock_labeler.h"
#include "step_functions.h"

namespace strata {

/// Free functions (not members) launch the lambdas: nvcc rejects extended lambdas in private
/// member functions.
template <class Exec>
void RunCellRanges(Exec& ex, int n, const uint32_t* keys, uint32_t sentinel, uint32_t* start,
                   uint32_t* end, int* active) {
    ex.For(n, [=] STRATA_HD(int i) { CellRangeAt(i, n, keys, sentinel, start, end, active); });
}
template <class Exec>
void RunSortKeys(Exec& ex, int n, ParticleView p, GridSpec g, uint32_t* keys, uint32_t* order) {
    ex.For(n, [=] STRATA_HD(int i) {
        keys[i] = SortKeyAt(i, p, g);
        order[i] = uint32_t(i);
    });
}
template <class Exec, class T>
void RunGather(Exec& ex, int n, const uint32_t* order, const T* src, T* dst) {
    ex.For(n, [=] STRATA_HD(int i) { dst[i] = src[order[i]]; });
}
/// indexOf[id[i]] = i: where each particle (by creation id) lies in cell order now.
template <class Exec>
void RunIndexOfId(Exec& ex, int n, const uint32_t* id, uint32_t* indexOf) {
    ex.For(n, [=] STRATA_HD(int i) { indexOf[id[i]] = uint32_t(i); });
}
/// flags[id[i]] = 1 where particle i is rock still there (solute, not dissolved), else 0.
template <class Exec>
void RunRockLeftById(Exec& ex, int n, const Vec4* pos, const float* dissolvedAt, const uint32_t* id,
                     uint8_t* flags) {
    ex.For(n, [=] STRATA_HD(int i) {
        flags[id[i]] = KindOf(pos[i]) == int(ParticleKind::Solute) && dissolvedAt[i] < 0.0f;
    });
}
/// Rock seen at the last look (seen[id]) that is gone now: seen[id] cleared, id appended to
/// `gone` at a slot of the counter `count` (thread order: the caller sorts). Each id is one
/// thread's, so seen needs no atomics.
template <class Exec>
void RunRockGoneById(Exec& ex, int n, const Vec4* pos, const float* dissolvedAt, const uint32_t* id,
                     uint8_t* seen, uint32_t* gone, int* count) {
    ex.For(n, [=] STRATA_HD(int i) {
        const uint32_t k = id[i];
        if (!seen[k] || (KindOf(pos[i]) == int(ParticleKind::Solute) && dissolvedAt[i] < 0.0f))
            return;
        seen[k] = 0;
        gone[AtomicFetchIncrement(count)] = k;
    });
}
/// out[j] = pos of the particle of creation id ids[j] (indexOf: RunIndexOfId).
template <class Exec>
void RunPositionsById(Exec& ex, int k, const uint32_t* ids, const uint32_t* indexOf,
                      const Vec4* pos, Vec4* out) {
    ex.For(k, [=] STRATA_HD(int j) { out[j] = pos[indexOf[ids[j]]]; });
}
/// The body and offset of the particles of creation ids ids[j] (indexOf: RunIndexOfId).
template <class Exec>
void RunUpdateBodyParticles(Exec& ex, int k, const uint32_t* ids, const uint32_t* indexOf,
                            const int32_t* body, const Vec4* offsets, int32_t* bodyOut,
                            Vec4* offsetOut) {
    ex.For(k, [=] STRATA_HD(int j) {
        const uint32_t i = indexOf[ids[j]];
        bodyOut[i] = body[j];
        offsetOut[i] = offsets[j];
    });
}
/// The body particles' (listed by id) index, body, fluid force and position, compacted.
template <class Exec>
void RunGatherBodyLoads(Exec& ex, int k, const uint32_t* ids, const uint32_t* indexOf,
                        const int32_t* body, const Vec4* force, const Vec4* pos, uint32_t* outIndex,
                        int32_t* outBody, Vec4* outForce, Vec4* outPos) {
    ex.For(k, [=] STRATA_HD(int j) {
        const uint32_t i = indexOf[ids[j]];
        outIndex[j] = i;
        outBody[j] = body[i];
        outForce[j] = force[i];
        outPos[j] = pos[i];
    });
}
template <class Exec>
void RunSolidVolumes(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, float cellVol,
                     bool fading) {
    ex.For(n, [=] STRATA_HD(int i) { SolidVolumeAt(i, p, g, c, cellVol, fading); });
}
template <class Exec>
void RunSoluteVolumes(Exec& ex, int n, ParticleView p, DissolutionParams d, float cellVol,
                      double* out) {
    ex.For(n, [=] STRATA_HD(int i) { out[i] = SoluteVolumeAt(i, p, d, cellVol); });
}
template <class Exec>
void RunDensity(Exec& ex, int n, ParticleView p, GridView g, StepConstants c) {
    ex.For(n, [=] STRATA_HD(int i) { DensityAt(i, p, g, c); });
}
template <class Exec>
void RunAcceleration(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, float t,
                     bool withPressure, Vec2* stats) {
    ex.For(n, [=] STRATA_HD(int i) { AccelerationAt(i, p, g, c, t, withPressure, stats); });
}
template <class Exec>
void RunDfsphFactor(Exec& ex, int n, ParticleView p, GridView g, StepConstants c,
                    float* invDiagonal) {
    ex.For(n, [=] STRATA_HD(int i) { DfsphFactorAt(i, p, g, c, invDiagonal); });
}
template <class Exec>
void RunDfsphPredict(Exec& ex, int n, ParticleView p, GridView g, StepConstants c,
                     const float* invDiagonal, float dt, bool divergence, float* k,
                     double* residual) {
    ex.For(n, [=] STRATA_HD(int i) {
        DfsphPredictAt(i, p, g, c, invDiagonal, dt, divergence, k, residual);
    });
}
template <class Exec>
void RunDfsphCorrect(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, const float* k,
                     float dt, Vec2* kSum, int component) {
    ex.For(n, [=] STRATA_HD(int i) { DfsphCorrectVelocityAt(i, p, g, c, k, dt, kSum, component); });
}
template <class Exec>
void RunDfsphWarmStart(Exec& ex, int n, Vec2* kSum, int component, float* k) {
    ex.For(n, [=] STRATA_HD(int i) { DfsphWarmStartAt(i, kSum, component, k); });
}
template <class Exec>
void RunKick(Exec& ex, int n, ParticleView p, float dt) {
    ex.For(n, [=] STRATA_HD(int i) { KickAt(i, p, dt); });
}
template <class Exec>
void RunDrift(Exec& ex, int n, ParticleView p, StepConstants c, float dt, int* clamped) {
    ex.For(n, [=] STRATA_HD(int i) { DriftAt(i, p, c, dt, clamped); });
}
template <class Exec>
void RunCellFlow(Exec& ex, int cellCount, ParticleView p, GridView g, StepConstants c,
                 CellFlowView cells) {
    ex.For(cellCount, [=] STRATA_HD(int k) { CellFlowAt(k, p, g, c, cells); });
}
template <class Exec>
void RunDissolve(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, DissolutionParams d,
                 CellFlowView cells, SolidBodies bodies, float dt, float t, int* dissolvedCount) {
    ex.For(n, [=] STRATA_HD(int i) { DissolveAt(i, p, g, c, d, cells, bodies, dt, t); });
    ex.For(n, [=] STRATA_HD(int i) { RemoveDissolvedAt(i, p, dissolvedCount); });
}
template <class Exec>
void RunRiverExchange(Exec& ex, int n, ParticleView p, StepConstants c, float t,
                      const uint8_t* corridor, const Vec4* inflowVelocity) {
    ex.For(n, [=] STRATA_HD(int i) { RiverExchangeAt(i, p, c, t, corridor, inflowVelocity); });
}
template <class Exec>
void RunIntegrate(Exec& ex, int n, ParticleView p, StepConstants c, float dt, int* clamped) {
    ex.For(n, [=] STRATA_HD(int i) { IntegrateAt(i, p, c, dt, clamped); });
}
template <class Exec>
void RunBodyPoses(Exec& ex, int n, ParticleView p, BodyView b) {
    ex.For(n, [=] STRATA_HD(int i) { BodyParticlePoseAt(i, p, b); });
}
template <class Exec>
void RunMarkBodies(Exec& ex, int n, ParticleView p, BodyView b) {
    ex.For(n, [=] STRATA_HD(int i) { MarkBodyParticleAt(i, p, b); });
}
template <class Exec>
void RunBodyForces(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, bool withPressure,
                   BodyView b) {
    ex.For(n, [=] STRATA_HD(int i) { BodyFluidForceAt(i, p, g, c, withPressure, b); });
}
template <class Exec>
void RunNeighbourCount(Exec& ex, int n, ParticleView p, GridView g, float h2, int* counts) {
    ex.For(n, [=] STRATA_HD(int i) {
        const Vec3 xi = Xyz(p.pos[i]);
        int count = 0;
        ForEachNeighbourCandidate(g, xi, [&](uint32_t j, Vec3 shift) {
            count += (j != uint32_t(i)) && Norm2(xi - (Xyz(p.pos[j]) + shift)) < h2;
        });
        counts[i] = count;
    });
}

/// The particle arrays that travel with the per-step sort (acc is recomputed every step).
template <class Exec>
struct SortedArrays {
    DeviceBuffer<Vec4> pos, vel;
    DeviceBuffer<Vec2> rhoP;
    DeviceBuffer<Vec2> solidField;
    DeviceBuffer<float> energy, activation, dissolvedAt;
    DeviceBuffer<int32_t> layer;
    DeviceBuffer<uint32_t> id;
    DeviceBuffer<Vec2> kSum;        ///< DFSPH only: the k sums of the density and divergence solves
    DeviceBuffer<int32_t> body;     ///< rigid bodies only (empty without): BodyView::body
    DeviceBuffer<Vec4> bodyOffset;  ///< rigid bodies only: BodyView::offset

    SortedArrays() = default;
    SortedArrays(Backend b, size_t n, bool dfsph)
        : pos(b, n),
          vel(b, n),
          rhoP(b, n),
          solidField(b, n),
          energy(b, n),
          activation(b, n),
          dissolvedAt(b, n),
          layer(b, n),
          id(b, n),
          kSum(b, dfsph ? n : 0) {}

    void GatherFrom(Exec& ex, int n, const uint32_t* order, SortedArrays& src) {
        RunGather(ex, n, order, src.pos.data(), pos.data());
        RunGather(ex, n, order, src.vel.data(), vel.data());
        RunGather(ex, n, order, src.rhoP.data(), rhoP.data());
        RunGather(ex, n, order, src.solidField.data(), solidField.data());
        RunGather(ex, n, order, src.energy.data(), energy.data());
        RunGather(ex, n, order, src.activation.data(), activation.data());
        RunGather(ex, n, order, src.dissolvedAt.data(), dissolvedAt.data());
        RunGather(ex, n, order, src.layer.data(), layer.data());
        RunGather(ex, n, order, src.id.data(), id.data());
        if (kSum.size() > 0) RunGather(ex, n, order, src.kSum.data(), kSum.data());
        if (src.body.size() > 0) {
            if (body.size() == 0) {
                body = DeviceBuffer<int32_t>(Exec::kBackend, src.body.size());
                bodyOffset = DeviceBuffer<Vec4>(Exec::kBackend, src.body.size());
            }
            RunGather(ex, n, order, src.body.data(), body.data());
            RunGather(ex, n, order, src.bodyOffset.data(), bodyOffset.data());
        }
    }
};

template <class Exec>
class EngineImpl final : public StepEngine {
  public:
    EngineImpl(const EngineConfig& config, const HostParticles& init)
        : cfg_(config), n_(int(init.size())), active_(n_) {
        const Backend b = Exec::kBackend;
        const size_t n = init.size();
        const bool dfsph = cfg_.solver == PressureSolver::Dfsph;
        cur_ = SortedArrays<Exec>(b, n, dfsph);
        alt_ = SortedArrays<Exec>(b, n, dfsph);
        acc_ = DeviceBuffer<Vec4>(b, n);
        stats_ = DeviceBuffer<Vec2>(b, n);
        keys_ = DeviceBuffer<uint32_t>(b, n);
        keysSorted_ = DeviceBuffer<uint32_t>(b, n);
        order_ = DeviceBuffer<uint32_t>(b, n);
        orderSorted_ = DeviceBuffer<uint32_t>(b, n);
        cellStart_ = DeviceBuffer<uint32_t>(b, cfg_.grid.CellCount());
        cellEnd_ = DeviceBuffer<uint32_t>(b, cfg_.grid.CellCount());
        scalars_ = DeviceBuffer<int>(b, 3);
        if (cfg_.constants.forces.openRiver.enabled && !cfg_.riverColumns.empty())
            riverColumns_ = DeviceBuffer<uint8_t>(b, cfg_.riverColumns);
        if (cfg_.constants.forces.openRiver.enabled && !cfg_.riverInflowVelocity.empty())
            riverInflows_ = DeviceBuffer<Vec4>(b, cfg_.riverInflowVelocity);
        if (FaceFilterBeyondKernel(cfg_.dissolution, cfg_.constants.kernel.h)) {
            cellFlow_ = DeviceBuffer<Vec4>(b, cfg_.grid.CellCount());
            cellMoment_ = DeviceBuffer<Vec4>(b, cfg_.grid.CellCount());
        }
        if (dfsph) {
            ex_.Fill(reinterpret_cast<uint32_t*>(cur_.kSum.data()), 0u, 2 * n);
            invDiagonal_ = DeviceBuffer<float>(b, n);
            k_ = DeviceBuffer<float>(b, n);
            residual_ = DeviceBuffer<double>(b, n);
        }
        for (const Vec4& x : init.pos) fluidCount_ += KindOf(x) == int(ParticleKind::Fluid);
        cur_.pos.Upload(init.pos);
        cur_.vel.Upload(init.vel);
        cur_.energy.Upload(init.energy);
        cur_.activation.Upload(init.activation);
        cur_.dissolvedAt.Upload(init.dissolvedAt);
        cur_.layer.Upload(init.layer);
        cur_.id.Upload(init.id);
        ex_.Fill(reinterpret_cast<uint32_t*>(cur_.rhoP.data()), 0u, 2 * n);
        ex_.Fill(reinterpret_cast<uint32_t*>(cur_.solidField.data()), 0u, 2 * n);
    }

    StepProbe PrepareStep(float time, bool solidChanged) override {
        SortByCell();
        StepProbe probe;
        probe.activeCount = active_;
        if (solidChanged)
            RunSolidVolumes(
                ex_, active_, View(), Grid(), cfg_.constants, SoluteCellVolume(),
                cfg_.dissolution.enabled && cfg_.dissolution.model == DissolutionModel::Surface);
        if (bodies_ > 0) RunMarkBodies(ex_, active_, View(), Bodies());
        const bool dfsph = cfg_.solver == PressureSolver::Dfsph;
        if (dfsph) {
            RunDfsphFactor(ex_, active_, View(), Grid(), cfg_.constants, invDiagonal_.data());
            // B&K 2017 Alg. 1: the divergence solve follows the position update; here it opens
            // the next step (nothing to correct before the first one).
            if (lastDt_ > 0.0f) {
                const SolveReport s = Solve(lastDt_, true);
                probe.divergenceIterations = s.iterations;
                probe.divergenceConverged = s.converged;
            }
        } else {
            RunDensity(ex_, active_, View(), Grid(), cfg_.constants);
        }
        RunAcceleration(ex_, active_, View(), Grid(), cfg_.constants, time, !dfsph, stats_.data());
        if (bodies_ > 0)
            RunBodyForces(ex_, active_, View(), Grid(), cfg_.constants, !dfsph, Bodies());
        const Vec2 m = ex_.MaxReduce(stats_.data(), active_);
        probe.maxSpeed2 = m.x;
        probe.maxAccel2 = m.y;
        return probe;
    }

    StepOutcome FinishStep(float dt, float time) override {
        StepOutcome out;
        int* dissolvedFlag = scalars_.data() + 1;
        int* clamped = scalars_.data() + 2;
        ex_.Fill(reinterpret_cast<uint32_t*>(dissolvedFlag), 0u, 2);
        if (cfg_.dissolution.enabled) {
            const CellFlowView cells{cellFlow_.data(), cellMoment_.data()};
            if (cellFlow_.size() > 0)
                RunCellFlow(ex_, int(cfg_.grid.CellCount()), View(), Grid(), cfg_.constants, cells);
            const SolidBodies bodies =
                bodies_ > 0 ? SolidBodies{cur_.body.data(), posesDevice_.data()} : SolidBodies{};
            RunDissolve(ex_, active_, View(), Grid(), cfg_.constants, cfg_.dissolution, cells,
                        bodies, dt, time, dissolvedFlag);
        }
        if (cfg_.solver == PressureSolver::Dfsph) {
            RunKick(ex_, active_, View(), dt);
            const SolveReport s = Solve(dt, false);
            out.densityIterations = s.iterations;
            out.densityConverged = s.converged;
            RunDrift(ex_, active_, View(), cfg_.constants, dt, clamped);
            lastDt_ = dt;
        } else {
            RunIntegrate(ex_, active_, View(), cfg_.constants, dt, clamped);
        }
        // Over all particles, not the active ones: the reserve lies beyond them.
        if (cfg_.constants.forces.openRiver.enabled)
            RunRiverExchange(ex_, n_, View(), cfg_.constants, time + dt,
                             riverColumns_.size() > 0 ? riverColumns_.data() : nullptr,
                             riverInflows_.size() > 0 ? riverInflows_.data() : nullptr);
        int counters[2];  // one read for both: the dissolved flag and the clamp count
        ex_.ReadInts(dissolvedFlag, counters, 2);
        out.dissolvedAny = counters[0] != 0;
        out.clampedAtDomain = counters[1];
        return out;
    }

    HostParticles Download() const override {
        HostParticles h;
        h.pos = cur_.pos.Download(n_);
        h.vel = cur_.vel.Download(n_);
        h.energy = cur_.energy.Download(n_);
        h.activation = cur_.activation.Download(n_);
        h.dissolvedAt = cur_.dissolvedAt.Download(n_);
        h.layer = cur_.layer.Download(n_);
        h.id = cur_.id.Download(n_);
        const std::vector<Vec2> rhoP = cur_.rhoP.Download(n_);
        // p / rho^2: WCSPH keeps it in rhoP.y; DFSPH applies, over one step, the density
        // solve's k sum and the divergence solve's (both are impulses dt sum m (k_i + k_j) gradW).
        // DFSPH's alternates from step to step: its mean over many steps is the pressure field
        // (hydrostatic: within 1 % at 16 particles per metre), one step's value is not.
        const std::vector<Vec2> kSum =
            cur_.kSum.size() > 0 ? cur_.kSum.Download(n_) : std::vector<Vec2>{};
        h.density.resize(size_t(n_));
        h.pressure.resize(size_t(n_));
        for (int i = 0; i < n_; ++i) {
            const float pOverRho2 = kSum.empty() ? rhoP[i].y : kSum[i].x + kSum[i].y;
            h.density[i] = rhoP[i].x;
            // Solids hold (Psi, 0) or, body particles, (Psi, 1): no pressure of their own.
            const bool fluid = KindOf(h.pos[size_t(i)]) == int(ParticleKind::Fluid);
            h.pressure[i] = fluid ? pOverRho2 * rhoP[i].x * rhoP[i].x : 0.0f;
        }
        return h;
    }

    EngineState SaveState() const override {
        // The labeler's bonds are not state: without bodies no rock moved, so a restored run's
        // first labelling bonds the rock left exactly as the bonds found here hold it.
        if (bodies_ > 0) throw Error("checkpoint", "rigid bodies cannot be saved yet");
        EngineState s;
        const size_t n = size_t(n_);
        s.pos = cur_.pos.Download(n);
        s.vel = cur_.vel.Download(n);
        s.rhoP = cur_.rhoP.Download(n);
        s.solidField = cur_.solidField.Download(n);
        if (cur_.kSum.size() > 0) s.kSum = cur_.kSum.Download(n);
        s.energy = cur_.energy.Download(n);
        s.activation = cur_.activation.Download(n);
        s.dissolvedAt = cur_.dissolvedAt.Download(n);
        s.layer = cur_.layer.Download(n);
        s.id = cur_.id.Download(n);
        s.lastDt = lastDt_;
        return s;
    }

    void RestoreState(const EngineState& s) override {
        const size_t n = size_t(n_);
        const bool sizes = s.pos.size() == n && s.vel.size() == n && s.rhoP.size() == n &&
                           s.solidField.size() == n && s.energy.size() == n &&
                           s.activation.size() == n && s.dissolvedAt.size() == n &&
                           s.layer.size() == n && s.id.size() == n &&
                           s.kSum.size() == cur_.kSum.size();
        if (!sizes)
            throw Error("checkpoint",
                        "the saved state holds other particle arrays than this "
                        "scene's " +
                            std::to_string(n_) + " particles");
        cur_.pos.Upload(s.pos);
        cur_.vel.Upload(s.vel);
        cur_.rhoP.Upload(s.rhoP);
        cur_.solidField.Upload(s.solidField);
        if (cur_.kSum.size() > 0) cur_.kSum.Upload(s.kSum);
        cur_.energy.Upload(s.energy);
        cur_.activation.Upload(s.activation);
        cur_.dissolvedAt.Upload(s.dissolvedAt);
        cur_.layer.Upload(s.layer);
        cur_.id.Upload(s.id);
        lastDt_ = s.lastDt;
        sorted_ = false;  // the cell ranges index the constructor's order, not this one
        indexOfIdCurrent_ = false;
    }

    int ActiveCount() const override { return active_; }

    double SoluteVolume() override {
        if (active_ == 0) return 0.0;
        if (volume_.size() < size_t(n_)) volume_ = DeviceBuffer<double>(Exec::kBackend, size_t(n_));
        RunSoluteVolumes(ex_, active_, View(), cfg_.dissolution, SoluteCellVolume(),
                         volume_.data());
        return ex_.Sum(volume_.data(), active_);
    }

    std::vector<int> NeighbourCounts() override {
        SortByCell();
        DeviceBuffer<int> counts(Exec::kBackend, size_t(std::max(active_, 1)));
        RunNeighbourCount(ex_, active_, View(), Grid(), cfg_.constants.kernel.h2, counts.data());
        const std::vector<int> inCellOrder = counts.Download(size_t(active_));
        const std::vector<uint32_t> ids = cur_.id.Download(size_t(active_));
        std::vector<int> byId(size_t(n_), -1);
        for (size_t i = 0; i < ids.size(); ++i) byId[ids[i]] = inCellOrder[i];
        return byId;
    }

    RockComponentCounts LabelRockComponents(const ComponentParams& params) override {
        if (!labeler_.HasBonds()) {
            if (!sorted_) SortByCell();
            crowded_ = labeler_.FindBonds(ex_, View(), Grid(), params);
        }
        RockComponentCounts counts = labeler_.Label(ex_, View());
        counts.crowded = crowded_;
        labelled_ = true;
        lastBodyParticles_ = counts.bodyParticles;
        return counts;
    }

    std::vector<uint32_t> RockLabelsById() override {
        return labelled_ ? labeler_.Labels() : std::vector<uint32_t>{};
    }

    RockBodyMembers RockBodyMembersById() override {
        return labelled_ ? labeler_.BodyMembers(ex_, lastBodyParticles_) : RockBodyMembers{};
    }

    void AttachBodies(const std::vector<uint32_t>& ids, const std::vector<int32_t>& body,
                      const std::vector<Vec4>& offsets, int bodies) override {
        const Backend b = Exec::kBackend;
        if (bodies_ == 0) {  // the body arrays, made at the first bodies: no body anywhere yet
            cur_.body = DeviceBuffer<int32_t>(b, size_t(n_));
            ex_.Fill(reinterpret_cast<uint32_t*>(cur_.body.data()), 0xffffffffu, size_t(n_));
            cur_.bodyOffset = DeviceBuffer<Vec4>(b, size_t(n_));
            ex_.Fill(reinterpret_cast<uint32_t*>(cur_.bodyOffset.data()), 0u, 4 * size_t(n_));
            bodyForce_ = DeviceBuffer<Vec4>(b, size_t(n_));
            ex_.Fill(reinterpret_cast<uint32_t*>(bodyForce_.data()), 0u, 4 * size_t(n_));
        }
        poses_.resize(size_t(bodies), BodyPose{});
        posesDevice_ = DeviceBuffer<BodyPose>(b, poses_);
        bodies_ = bodies;
        WriteBodyParticles(ids, body, offsets);
        // The body particles by creation id, ascending: the new ones merged into the list.
        std::vector<uint32_t> added = ids;
        std::sort(added.begin(), added.end());
        std::vector<uint32_t> listed;
        listed.reserve(bodyIdList_.size() + added.size());
        std::merge(bodyIdList_.begin(), bodyIdList_.end(), added.begin(), added.end(),
                   std::back_inserter(listed));
        bodyIdList_ = std::move(listed);
        bodyIds_ = DeviceBuffer<uint32_t>(b, bodyIdList_);
        loadIndex_ = DeviceBuffer<uint32_t>(b, bodyIdList_.size());
        loadBody_ = DeviceBuffer<int32_t>(b, bodyIdList_.size());
        loadForce_ = DeviceBuffer<Vec4>(b, bodyIdList_.size());
        loadPos_ = DeviceBuffer<Vec4>(b, bodyIdList_.size());
    }

    std::vector<uint8_t> RockLeftById() override {
        if (rockSeen_.size() != size_t(n_))
            rockSeen_ = DeviceBuffer<uint8_t>(Exec::kBackend, size_t(n_));
        RunRockLeftById(ex_, n_, cur_.pos.data(), cur_.dissolvedAt.data(), cur_.id.data(),
                        rockSeen_.data());
        return rockSeen_.Download();
    }

    std::vector<uint32_t> RockGoneById() override {
        if (rockSeen_.size() != size_t(n_)) return {};
        if (gone_.size() != size_t(n_)) gone_ = DeviceBuffer<uint32_t>(Exec::kBackend, size_t(n_));
        ex_.Fill(reinterpret_cast<uint32_t*>(scalars_.data()), 0u, 1);
        RunRockGoneById(ex_, n_, cur_.pos.data(), cur_.dissolvedAt.data(), cur_.id.data(),
                        rockSeen_.data(), gone_.data(), scalars_.data());
        const int count = ex_.ReadInt(scalars_.data());
        std::vector<uint32_t> ids = gone_.Download(size_t(count));
        std::sort(ids.begin(), ids.end());
        return ids;
    }

    std::vector<Vec4> PositionsById(const std::vector<uint32_t>& ids) override {
        for (const uint32_t id : ids)
            if (id >= uint32_t(n_))
                throw Error("particles", "creation id " + std::to_string(id) + " of " +
                                             std::to_string(n_) + " particles");
        if (ids.empty()) return {};
        const Backend b = Exec::kBackend;
        const DeviceBuffer<uint32_t> wanted(b, ids);
        DeviceBuffer<Vec4> out(b, ids.size());
        RunPositionsById(ex_, int(ids.size()), wanted.data(), IndexOfId(), cur_.pos.data(),
                         out.data());
        return out.Download();
    }

    void UpdateBodyParticles(const std::vector<uint32_t>& ids, const std::vector<int32_t>& body,
                             const std::vector<Vec4>& offsets) override {
        if (body.size() != ids.size() || offsets.size() != ids.size())
            throw Error("rigid bodies", "one body and one offset per particle id expected");
        if (bodies_ == 0) throw Error("rigid bodies", "no bodies attached");
        for (size_t j = 0; j < ids.size(); ++j)
            if (ids[j] >= uint32_t(n_) || body[j] < -1 || body[j] >= bodies_)
                throw Error("rigid bodies", "particle id " + std::to_string(ids[j]) + " or body " +
                                                std::to_string(body[j]) + " out of range");
        WriteBodyParticles(ids, body, offsets);
    }

    void SetBodyPoses(const std::vector<BodyPose>& poses) override {
        poses_ = poses;
        posesDevice_.Upload(poses_);
        RunBodyPoses(ex_, n_, View(), Bodies());
    }

    /// Only the body particles travel (compacted on the device by their id list, then put in
    /// cell order): the sums run over the active particles in cell order, as a download of
    /// every particle would give them, at the cost of the bodies' particles instead of all.
    std::vector<BodyLoad> BodyLoads() override {
        std::vector<BodyLoad> loads(static_cast<size_t>(bodies_));
        const int k = int(bodyIds_.size());
        RunGatherBodyLoads(ex_, k, bodyIds_.data(), IndexOfId(), cur_.body.data(),
                           bodyForce_.data(), cur_.pos.data(), loadIndex_.data(), loadBody_.data(),
                           loadForce_.data(), loadPos_.data());
        const std::vector<uint32_t> index = loadIndex_.Download();
        const std::vector<int32_t> listedBody = loadBody_.Download();
        const std::vector<Vec4> listedForce = loadForce_.Download(),
                                listedPos = loadPos_.Download();
        std::vector<uint32_t> inCellOrder;
        inCellOrder.reserve(index.size());
        for (size_t j = 0; j < index.size(); ++j)
            if (index[j] < uint32_t(active_)) inCellOrder.push_back(uint32_t(j));
        std::sort(inCellOrder.begin(), inCellOrder.end(),
                  [&](uint32_t a, uint32_t b) { return index[a] < index[b]; });
        for (const uint32_t j : inCellOrder) {
            const int32_t bj = listedBody[j];
            if (bj < 0) continue;
            const Vec4& fj = listedForce[j];
            const Vec4& pj = listedPos[j];
            BodyLoad& l = loads[size_t(bj)];
            const Vec3 c = poses_[size_t(bj)].centre;
            const double f[3] = {fj.x, fj.y, fj.z};
            const double r[3] = {double(pj.x) - c.x, double(pj.y) - c.y, double(pj.z) - c.z};
            for (int k = 0; k < 3; ++k) l.force[k] += f[k];
            l.torque[0] += r[1] * f[2] - r[2] * f[1];
            l.torque[1] += r[2] * f[0] - r[0] * f[2];
            l.torque[2] += r[0] * f[1] - r[1] * f[0];
        }
        return loads;
    }

  private:
    /// The body and body-frame offset of the particles of creation ids `ids`, in place.
    void WriteBodyParticles(const std::vector<uint32_t>& ids, const std::vector<int32_t>& body,
                            const std::vector<Vec4>& offsets) {
        if (ids.empty()) return;
        const Backend b = Exec::kBackend;
        const DeviceBuffer<uint32_t> idsDevice(b, ids);
        const DeviceBuffer<int32_t> bodyDevice(b, body);
        const DeviceBuffer<Vec4> offsetDevice(b, offsets);
        RunUpdateBodyParticles(ex_, int(ids.size()), idsDevice.data(), IndexOfId(),
                               bodyDevice.data(), offsetDevice.data(), cur_.body.data(),
                               cur_.bodyOffset.data());
    }

    struct SolveReport {
        int iterations = 0;
        bool converged = true;
    };

    /// A DFSPH pressure solve (B&K 2017 Alg. 2 and 3): warm start from the last step's k sums,
    /// then predict each particle's compression and k, stop once the mean residual over the
    /// fluid is within tolerance (after the minimum number of iterations), else correct the
    /// velocities and predict again. The mean is an ordered reduction (Exec::Sum), so the
    /// iteration count is the same on every rerun.
    SolveReport Solve(float dt, bool divergence) {
        const int component = divergence ? 1 : 0;
        RunDfsphPredict(ex_, active_, View(), Grid(), cfg_.constants, invDiagonal_.data(), dt,
                        divergence, k_.data(), residual_.data());
        RunDfsphWarmStart(ex_, active_, cur_.kSum.data(), component, k_.data());
        RunDfsphCorrect(ex_, active_, View(), Grid(), cfg_.constants, k_.data(), dt,
                        cur_.kSum.data(), -1);
        const DfsphTolerances& tol = cfg_.dfsph;
        const int minIterations =
            divergence ? tol.minDivergenceIterations : tol.minDensityIterations;
        const double eta = divergence ? tol.divergence : tol.density;
        const double fluid = double(fluidCount_ > 0 ? fluidCount_ : 1);
        SolveReport report;
        for (int it = 0;; ++it) {
            RunDfsphPredict(ex_, active_, View(), Grid(), cfg_.constants, invDiagonal_.data(), dt,
                            divergence, k_.data(), residual_.data());
            const double mean = ex_.Sum(residual_.data(), active_) / fluid;
            if (it >= minIterations && mean <= eta) break;
            if (it >= tol.maxIterations) {
                report.converged = !(mean > eta);  // NaN counts as not converged
                break;
            }
            RunDfsphCorrect(ex_, active_, View(), Grid(), cfg_.constants, k_.data(), dt,
                            cur_.kSum.data(), component);
            report.iterations = it + 1;
        }
        return report;
    }

    float SoluteCellVolume() const {
        const float d = cfg_.dissolution.soluteSpacing;
        return d * d * d;
    }

    /// Stable sort by cell key (identical permutation on both backends), gather every array
    /// into cell order, then mark each cell's range. Dissolved particles sort to the end.
    void SortByCell() {
        const uint32_t sentinel = cfg_.grid.SentinelKey();
        RunSortKeys(ex_, n_, View(), cfg_.grid, keys_.data(), order_.data());
        ex_.SortPairs(keys_.data(), keysSorted_.data(), order_.data(), orderSorted_.data(), n_,
                      sentinel);
        alt_.GatherFrom(ex_, n_, orderSorted_.data(), cur_);
        std::swap(cur_, alt_);
        ex_.Fill(cellStart_.data(), kEmptyCell, cellStart_.size());
        ex_.Fill(reinterpret_cast<uint32_t*>(scalars_.data()), 0u, 1);
        RunCellRanges(ex_, n_, keysSorted_.data(), sentinel, cellStart_.data(), cellEnd_.data(),
                      scalars_.data());
        active_ = n_ > 0 ? ex_.ReadInt(scalars_.data()) : 0;
        sorted_ = true;
        indexOfIdCurrent_ = false;
    }

    /// By creation id: the particle's index in cell order, made once per order (the sort and a
    /// restored state change it; the body loads, reshapes and position reads share it).
    const uint32_t* IndexOfId() {
        if (indexOfId_.size() != size_t(n_))
            indexOfId_ = DeviceBuffer<uint32_t>(Exec::kBackend, size_t(n_));
        if (!indexOfIdCurrent_) RunIndexOfId(ex_, n_, cur_.id.data(), indexOfId_.data());
        indexOfIdCurrent_ = true;
        return indexOfId_.data();
    }

    ParticleView View() {
        return {n_,
                cur_.pos.data(),
                cur_.vel.data(),
                cur_.rhoP.data(),
                acc_.data(),
                cur_.solidField.data(),
                cur_.energy.data(),
                cur_.activation.data(),
                cur_.layer.data(),
                cur_.dissolvedAt.data(),
                cur_.id.data()};
    }
    BodyView Bodies() {
        return {cur_.body.data(), cur_.bodyOffset.data(), posesDevice_.data(), bodyForce_.data()};
    }
    GridView Grid() const { return {cfg_.grid, cellStart_.data(), cellEnd_.data()}; }

    EngineConfig cfg_;
    Exec ex_;
    int n_;
    int active_;
    SortedArrays<Exec> cur_, alt_;
    DeviceBuffer<Vec4> acc_;
    DeviceBuffer<Vec2> stats_;
    DeviceBuffer<uint32_t> keys_, keysSorted_, order_, orderSorted_, cellStart_, cellEnd_;
    DeviceBuffer<Vec4> cellFlow_, cellMoment_;  ///< face filter only: CellFlowAt's sums
    DeviceBuffer<uint8_t> riverColumns_;        ///< a river's corridor (RiverExchangeAt)
    DeviceBuffer<Vec4> riverInflows_;           ///< its inflows' velocities
    /// [0] active count, [1] "something dissolved" flag, [2] particles clamped at the domain
    DeviceBuffer<int> scalars_;
    // DFSPH only (empty for WCSPH): 1 / a_i, k_i of the current iteration, per-particle residual.
    DeviceBuffer<float> invDiagonal_, k_;
    DeviceBuffer<double> residual_;
    DeviceBuffer<double> volume_;  ///< per-particle rock volume for SoluteVolume (made on use)
    size_t fluidCount_ = 0;
    float lastDt_ = 0.0f;  ///< the step the divergence solve corrects after
    RockLabeler<Exec> labeler_;
    bool sorted_ = false;        ///< the cell ranges index the particles (after one sort)
    bool labelled_ = false;      ///< labeler_ holds a labelling
    int crowded_ = 0;            ///< RockComponentCounts::crowded of the bonds found
    int lastBodyParticles_ = 0;  ///< RockComponentCounts::bodyParticles of the last labelling
    /// By creation id: 1 where rock was there at the last RockLeftById / RockGoneById (made at
    /// the first RockLeftById); gone_ holds RockGoneById's list.
    DeviceBuffer<uint8_t> rockSeen_;
    DeviceBuffer<uint32_t> gone_;
    // Rigid bodies (all empty and bodies_ == 0 until AttachBodies): the fluid's force on each
    // body particle in cell order, and the poses (host copy and device copy).
    int bodies_ = 0;
    DeviceBuffer<Vec4> bodyForce_;
    std::vector<BodyPose> poses_;
    DeviceBuffer<BodyPose> posesDevice_;
    DeviceBuffer<uint32_t> bodyIds_;    ///< the body particles' creation ids, ascending
    std::vector<uint32_t> bodyIdList_;  ///< the same on the host (AttachBodies merges into it)
    DeviceBuffer<uint32_t> indexOfId_;  ///< by creation id: the particle's index (IndexOfId)
    bool indexOfIdCurrent_ = false;     ///< indexOfId_ holds the present order
    DeviceBuffer<uint32_t> loadIndex_;  ///< per listed body particle: BodyLoads' compaction
    DeviceBuffer<int32_t> loadBody_;
    DeviceBuffer<Vec4> loadForce_, loadPos_;
};

}  // namespace strata

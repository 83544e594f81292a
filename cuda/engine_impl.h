// EngineImpl<Exec>: the step pipeline, shared by the CPU (OpenMP) and CUDA backends. Exec
// supplies parallel-for, a stable key sort, a max-reduction and fills; everything else is here.
#pragma once

#include <algorithm>
#include <utility>

#include "device_buffer.h"
#include "engine.h"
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
template <class Exec>
void RunSolidVolumes(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, float cellVol) {
    ex.For(n, [=] STRATA_HD(int i) { SolidVolumeAt(i, p, g, c, cellVol); });
}
template <class Exec>
void RunDensity(Exec& ex, int n, ParticleView p, GridView g, StepConstants c) {
    ex.For(n, [=] STRATA_HD(int i) { DensityAt(i, p, g, c); });
}
template <class Exec>
void RunAcceleration(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, float t,
                     Vec2* stats) {
    ex.For(n, [=] STRATA_HD(int i) { AccelerationAt(i, p, g, c, t, stats); });
}
template <class Exec>
void RunDissolve(Exec& ex, int n, ParticleView p, GridView g, StepConstants c, DissolutionParams d,
                 float dt, float t, int* flag) {
    ex.For(n, [=] STRATA_HD(int i) { DissolveAt(i, p, g, c, d, dt, t, flag); });
}
template <class Exec>
void RunIntegrate(Exec& ex, int n, ParticleView p, StepConstants c, float dt) {
    ex.For(n, [=] STRATA_HD(int i) { IntegrateAt(i, p, c, dt); });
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
    DeviceBuffer<float> solidFraction, energy, activation, dissolvedAt;
    DeviceBuffer<int32_t> layer;
    DeviceBuffer<uint32_t> id;

    SortedArrays() = default;
    SortedArrays(Backend b, size_t n)
        : pos(b, n),
          vel(b, n),
          rhoP(b, n),
          solidFraction(b, n),
          energy(b, n),
          activation(b, n),
          dissolvedAt(b, n),
          layer(b, n),
          id(b, n) {}

    void GatherFrom(Exec& ex, int n, const uint32_t* order, SortedArrays& src) {
        RunGather(ex, n, order, src.pos.data(), pos.data());
        RunGather(ex, n, order, src.vel.data(), vel.data());
        RunGather(ex, n, order, src.rhoP.data(), rhoP.data());
        RunGather(ex, n, order, src.solidFraction.data(), solidFraction.data());
        RunGather(ex, n, order, src.energy.data(), energy.data());
        RunGather(ex, n, order, src.activation.data(), activation.data());
        RunGather(ex, n, order, src.dissolvedAt.data(), dissolvedAt.data());
        RunGather(ex, n, order, src.layer.data(), layer.data());
        RunGather(ex, n, order, src.id.data(), id.data());
    }
};

template <class Exec>
class EngineImpl final : public StepEngine {
  public:
    EngineImpl(const EngineConfig& config, const HostParticles& init)
        : cfg_(config), n_(int(init.size())), active_(n_) {
        const Backend b = Exec::kBackend;
        const size_t n = init.size();
        cur_ = SortedArrays<Exec>(b, n);
        alt_ = SortedArrays<Exec>(b, n);
        acc_ = DeviceBuffer<Vec4>(b, n);
        stats_ = DeviceBuffer<Vec2>(b, n);
        keys_ = DeviceBuffer<uint32_t>(b, n);
        keysSorted_ = DeviceBuffer<uint32_t>(b, n);
        order_ = DeviceBuffer<uint32_t>(b, n);
        orderSorted_ = DeviceBuffer<uint32_t>(b, n);
        cellStart_ = DeviceBuffer<uint32_t>(b, cfg_.grid.CellCount());
        cellEnd_ = DeviceBuffer<uint32_t>(b, cfg_.grid.CellCount());
        scalars_ = DeviceBuffer<int>(b, 2);
        cur_.pos.Upload(init.pos);
        cur_.vel.Upload(init.vel);
        cur_.energy.Upload(init.energy);
        cur_.activation.Upload(init.activation);
        cur_.dissolvedAt.Upload(init.dissolvedAt);
        cur_.layer.Upload(init.layer);
        cur_.id.Upload(init.id);
        ex_.Fill(reinterpret_cast<uint32_t*>(cur_.rhoP.data()), 0u, 2 * n);
        ex_.Fill(reinterpret_cast<uint32_t*>(cur_.solidFraction.data()), 0u, n);
    }

    StepProbe PrepareStep(float time, bool solidChanged) override {
        SortByCell();
        StepProbe probe;
        probe.activeCount = active_;
        if (solidChanged)
            RunSolidVolumes(ex_, active_, View(), Grid(), cfg_.constants, SoluteCellVolume());
        RunDensity(ex_, active_, View(), Grid(), cfg_.constants);
        RunAcceleration(ex_, active_, View(), Grid(), cfg_.constants, time, stats_.data());
        const Vec2 m = ex_.MaxReduce(stats_.data(), active_);
        probe.maxSpeed2 = m.x;
        probe.maxAccel2 = m.y;
        return probe;
    }

    bool FinishStep(float dt, float time) override {
        bool dissolved = false;
        if (cfg_.dissolution.enabled) {
            ex_.Fill(reinterpret_cast<uint32_t*>(scalars_.data() + 1), 0u, 1);
            RunDissolve(ex_, active_, View(), Grid(), cfg_.constants, cfg_.dissolution, dt, time,
                        scalars_.data() + 1);
            dissolved = ex_.ReadInt(scalars_.data() + 1) != 0;
        }
        RunIntegrate(ex_, active_, View(), cfg_.constants, dt);
        return dissolved;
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
        h.density.resize(size_t(n_));
        for (int i = 0; i < n_; ++i) h.density[i] = rhoP[i].x;
        return h;
    }

    int ActiveCount() const override { return active_; }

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

  private:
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
    }

    ParticleView View() {
        return {n_,
                cur_.pos.data(),
                cur_.vel.data(),
                cur_.rhoP.data(),
                acc_.data(),
                cur_.solidFraction.data(),
                cur_.energy.data(),
                cur_.activation.data(),
                cur_.layer.data(),
                cur_.dissolvedAt.data(),
                cur_.id.data()};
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
    DeviceBuffer<int> scalars_;  ///< [0] active count, [1] "something dissolved" flag
};

}  // namespace strata

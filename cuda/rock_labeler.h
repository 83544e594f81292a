// RockLabeler<Exec>: finds the rock's bonds once and labels its components on demand
// (rock_components.h); owns its buffers, made on first use (scenes that never ask pay nothing).
#pragma once

#include <algorithm>
#include <string>

#include "../src/common/error.h"
#include "device_buffer.h"
#include "rock_components.h"

namespace strata {

// Free functions launch the lambdas (nvcc rejects extended lambdas in private members).
template <class Exec>
void RunRockBonds(Exec& ex, int n, ParticleView p, GridView g, ComponentParams c, RockBonds b,
                  int* overflow) {
    ex.For(n, [=] STRATA_HD(int i) { RockBondsAt(i, p, g, c, b, overflow); });
}
template <class Exec>
void RunComponentInit(Exec& ex, int n, ParticleView p, uint32_t* parent) {
    ex.For(n, [=] STRATA_HD(int i) { ComponentInitAt(i, p, parent); });
}
template <class Exec>
void RunComponentHook(Exec& ex, int n, RockBonds b, uint32_t* parent) {
    ex.For(n, [=] STRATA_HD(int id) { ComponentHookAt(id, b, parent); });
}
template <class Exec>
void RunComponentRoot(Exec& ex, int n, uint32_t* parent) {
    ex.For(n, [=] STRATA_HD(int id) { ComponentRootAt(id, parent); });
}
template <class Exec>
void RunComponentLabel(Exec& ex, int n, ParticleView p, const uint32_t* parent, uint32_t* label,
                       int* counts) {
    ex.For(n, [=] STRATA_HD(int i) { ComponentLabelAt(i, p, parent, label, counts); });
}

/// Appends every body particle (label below kTerrainLabel) to ids / labels at a slot of the
/// counter `count` (thread order: the caller sorts); slots from `capacity` on are counted only.
template <class Exec>
void RunBodyMemberList(Exec& ex, int n, const uint32_t* labelById, int capacity, uint32_t* ids,
                       uint32_t* labels, int* count) {
    ex.For(n, [=] STRATA_HD(int id) {
        const uint32_t label = labelById[id];
        if (label >= kTerrainLabel) return;
        const int slot = AtomicFetchIncrement(count);
        if (slot >= capacity) return;
        ids[slot] = uint32_t(id);
        labels[slot] = label;
    });
}

template <class Exec>
class RockLabeler {
  public:
    bool HasBonds() const { return lower_.size() > 0; }

    /// Finds the bonds of the `p.n` particles, which the grid must index as they lie now.
    /// Returns how many particles had two rock neighbours on one side along one axis (0 on a
    /// lattice; the bonds are then incomplete).
    int FindBonds(Exec& ex, const ParticleView& p, const GridView& g, const ComponentParams& c) {
        const size_t n = size_t(std::max(p.n, 0));
        lower_ = DeviceBuffer<uint32_t>(Exec::kBackend, 3 * n);
        anchored_ = DeviceBuffer<uint8_t>(Exec::kBackend, n);
        parent_ = DeviceBuffer<uint32_t>(Exec::kBackend, n + 1);
        label_ = DeviceBuffer<uint32_t>(Exec::kBackend, n);
        counts_ = DeviceBuffer<int>(Exec::kBackend, 2);
        ex.Fill(reinterpret_cast<uint32_t*>(counts_.data()), 0u, 2);
        RunRockBonds(ex, p.n, p, g, c, Bonds(), counts_.data());
        return ex.ReadInt(counts_.data());
    }

    /// Labels the rock's components over the bonds (any cell order): init, hook, roots, labels,
    /// then one read of the two counters.
    RockComponentCounts Label(Exec& ex, const ParticleView& p) {
        ex.Fill(reinterpret_cast<uint32_t*>(counts_.data()), 0u, 2);
        RunComponentInit(ex, p.n, p, parent_.data());
        RunComponentHook(ex, p.n, Bonds(), parent_.data());
        RunComponentRoot(ex, p.n, parent_.data());
        RunComponentLabel(ex, p.n, p, parent_.data(), label_.data(), counts_.data());
        int counts[2];
        ex.ReadInts(counts_.data(), counts, 2);
        return {counts[0], counts[1]};
    }

    /// The last labelling's labels, by creation id.
    std::vector<uint32_t> Labels() const { return label_.Download(); }

    /// The last labelling's body particles, `bodyParticles` of them (its count), by id.
    RockBodyMembers BodyMembers(Exec& ex, int bodyParticles) {
        RockBodyMembers m;
        if (bodyParticles <= 0) return m;
        const size_t k = size_t(bodyParticles);
        DeviceBuffer<uint32_t> ids(Exec::kBackend, k), labels(Exec::kBackend, k);
        ex.Fill(reinterpret_cast<uint32_t*>(counts_.data()), 0u, 1);
        RunBodyMemberList(ex, int(label_.size()), label_.data(), bodyParticles, ids.data(),
                          labels.data(), counts_.data());
        if (ex.ReadInt(counts_.data()) != bodyParticles)
            throw Error("rock components", "the labels hold " +
                                               std::to_string(ex.ReadInt(counts_.data())) +
                                               " body particles, the labelling counted " +
                                               std::to_string(bodyParticles));
        const std::vector<uint32_t> id = ids.Download(), label = labels.Download();
        std::vector<uint32_t> order(k);
        for (size_t j = 0; j < k; ++j) order[j] = uint32_t(j);
        std::sort(order.begin(), order.end(),
                  [&](uint32_t a, uint32_t b) { return id[a] < id[b]; });
        m.ids.reserve(k);
        m.labels.reserve(k);
        for (const uint32_t j : order) {
            m.ids.push_back(id[j]);
            m.labels.push_back(label[j]);
        }
        return m;
    }

  private:
    RockBonds Bonds() { return {lower_.data(), anchored_.data()}; }

    DeviceBuffer<uint32_t> lower_;
    DeviceBuffer<uint8_t> anchored_;
    DeviceBuffer<uint32_t> parent_, label_;
    DeviceBuffer<int> counts_;
};

}  // namespace strata

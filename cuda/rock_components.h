// Connected components of the remaining rock: a lock-free union-find over the bonds between
// rock particles, written once for both compilers (Jaiganesh & Burtscher 2018, ECL-CC).
//
// Erodible rock (kind Solute with a finite E0) is what can break off. Rock that the scene holds
// fixed (kind Solute with E0 = kFixedRockActivation: the non-erodible shell under the sampled
// band, closed nodata columns, non-erodible layers) and the walls (kind Boundary) are anchors:
// every anchor belongs to one extra node, the ground, so a piece joined to the fixed rock or the
// walls is terrain and every other piece is a body.
//
// Bonds are found once, on the neighbour grid, at the first labelling: erodible rock particles
// that are face neighbours then are bonded, and one that touches an anchor then is anchored.
// Every later labelling finds the components of that bond graph over the rock not dissolved
// since, without a neighbour search. Rock that moves later (a body) keeps its bonds and gains
// none, so a piece that lands on the terrain or on another piece stays a body of its own.
//
// Nodes are creation ids plus one (node 0 is the ground). Every parent points to a smaller
// node, so a root is the smallest node of its set whatever order the threads hooked in
// (ECL-CC's invariant): a body's root is its smallest creation id plus one, and the ground is
// the root of every anchored set. Labels depend neither on the sort order nor on the threads.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "atomics.h"
#include "neighbour_grid.h"
#include "particles.h"

namespace strata {

/// Which particles touch when the bonds are found. Both distances must not exceed the neighbour
/// grid's cell size.
struct ComponentParams {
    /// Two rock particles (erodible or fixed) are joined when their centres are at most this far
    /// apart (m). At most one rock particle may lie within it on each side of a particle along
    /// each axis (the rock is a lattice).
    float rockRadius = 0.0f;
    /// Rock touches a wall particle when their centres are at most this far apart on every axis
    /// (m): the walls sit on the fluid lattice, offset from the rock lattice.
    float wallReach = 0.0f;
};

/// Face-connected rock on a lattice of spacing `soluteSpacing`, walls on one of `wallSpacing`.
/// Rock: 1.2 d_s. Any radius in (1, sqrt 2) d_s joins exactly the 6 face neighbours of the
/// lattice; 1.2 leaves 20 % for the rounding of float coordinates far from the origin. Two rock
/// cubes meeting only along an edge or at a corner share no area and carry no load, so a piece
/// hanging by an edge is a body (the voxel topology of src/export counts rock 26-connected, as
/// the closed cubes' union implies: that is shape, this is what holds). Walls: a rock cube of
/// side d_s and a wall cube of side d_w touch (or overlap) when their centres are within
/// (d_s + d_w) / 2 on every axis; 1 % is added for rounding.
inline ComponentParams FaceConnectedRock(float soluteSpacing, float wallSpacing) {
    return {1.2f * soluteSpacing, 0.505f * (soluteSpacing + wallSpacing)};
}

/// The bond graph, by creation id: each erodible rock particle's neighbours on its lower side
/// along x, y and z (node numbers; kNoNode where there is none), so each bond is held once, and
/// whether it touched an anchor.
struct RockBonds {
    uint32_t* lower;    ///< 3 per particle
    uint8_t* anchored;  ///< 1 per particle
};

/// A particle's part in the rock's components.
enum class RockRole : int { None = 0, Free = 1, FixedRock = 2, Wall = 3 };

STRATA_HD inline RockRole RoleOf(const Vec4& pos, float activation) {
    const int kind = KindOf(pos);
    if (kind == int(ParticleKind::Boundary)) return RockRole::Wall;
    if (kind != int(ParticleKind::Solute)) return RockRole::None;
    return activation == kFixedRockActivation ? RockRole::FixedRock : RockRole::Free;
}

/// Per-particle labels. Anything below kTerrainLabel is a body: the smallest creation id of it.
constexpr uint32_t kNotRock = 0xffffffffu;       ///< water, dissolved rock and walls
constexpr uint32_t kTerrainLabel = 0xfffffffeu;  ///< fixed rock and rock joined to it or the walls
/// The parent of a particle that takes no part (water, dissolved rock).
constexpr uint32_t kNoNode = 0xffffffffu;

/// What one labelling found.
struct RockComponentCounts {
    int bodies = 0;         ///< rock components joined to neither the fixed rock nor the walls
    int bodyParticles = 0;  ///< rock particles in them
    /// Particles that had two rock neighbours on one side along one axis when the bonds were
    /// found (the rock is not a lattice there and the bonds are incomplete): 0 on a lattice.
    int crowded = 0;
};

/// Bonds of the particle at cell-sorted position i: a scan of the neighbour grid. Two rock
/// particles on one side of it along one axis within the radius (not a lattice) are counted in
/// `overflow`.
STRATA_HD inline void RockBondsAt(int i, const ParticleView& p, const GridView& g,
                                  const ComponentParams& c, RockBonds b, int* overflow) {
    const Vec4 xi4 = p.pos[i];
    const uint32_t id = p.id[i];
    uint32_t lower[3] = {kNoNode, kNoNode, kNoNode};
    bool anchored = false;
    if (RoleOf(xi4, p.activation[i]) == RockRole::Free) {
        const Vec3 xi = Xyz(xi4);
        const float r2 = c.rockRadius * c.rockRadius;
        ForEachNeighbourCandidate(g, xi, [&](uint32_t j, Vec3 shift) {
            const Vec4 xj4 = p.pos[j];
            const RockRole rj = RoleOf(xj4, p.activation[j]);
            if (rj == RockRole::None || j == uint32_t(i)) return;
            const Vec3 d = xi - (Xyz(xj4) + shift);
            if (rj == RockRole::Wall) {
                anchored = anchored || (fabsf(d.x) <= c.wallReach && fabsf(d.y) <= c.wallReach &&
                                        fabsf(d.z) <= c.wallReach);
                return;
            }
            if (Norm2(d) > r2) return;
            if (rj == RockRole::FixedRock) {
                anchored = true;
                return;
            }
            // j lies below i along the axis of the displacement's largest component.
            const float ax = fabsf(d.x), ay = fabsf(d.y), az = fabsf(d.z);
            const int axis = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
            if ((axis == 0 ? d.x : axis == 1 ? d.y : d.z) <= 0.0f) return;
            if (lower[axis] != kNoNode) AtomicIncrement(overflow);
            lower[axis] = p.id[j] + 1;
        });
    }
    for (int a = 0; a < 3; ++a) b.lower[3 * size_t(id) + a] = lower[a];
    b.anchored[id] = anchored ? 1 : 0;
}

/// Node id + 1 starts as its own set (erodible rock), in the ground's (anchors) or in none
/// (water, dissolved rock).
STRATA_HD inline void ComponentInitAt(int i, const ParticleView& p, uint32_t* parent) {
    const RockRole r = RoleOf(p.pos[i], p.activation[i]);
    const uint32_t v = p.id[i] + 1;
    parent[v] = r == RockRole::Free ? v : (r == RockRole::None ? kNoNode : 0u);
    if (i == 0) parent[0] = 0;
}

/// The root of v's set, halving the path on the way (ECL-CC's `representative`): every node on
/// the path is linked to its grandparent, an ancestor in the same set, so concurrent finds and
/// hooks only ever move a parent to a smaller node of the same set.
STRATA_HD inline uint32_t Representative(uint32_t v, uint32_t* parent) {
    uint32_t curr = AtomicLoad(parent + v);
    if (curr == v) return v;
    uint32_t prev = v, next;
    while (curr > (next = AtomicLoad(parent + curr))) {
        AtomicStore(parent + prev, next);
        prev = curr;
        curr = next;
    }
    return curr;
}

/// Joins the sets of a and b: the larger root is hooked under the smaller with a compare-and-
/// swap; when another thread moved that root first, the hook retries from what it found there
/// (ECL-CC's hooking loop).
STRATA_HD inline void Unite(uint32_t a, uint32_t b, uint32_t* parent) {
    uint32_t ra = Representative(a, parent), rb = Representative(b, parent);
    while (ra != rb) {
        if (ra < rb) {
            const uint32_t seen = AtomicCas(parent + rb, rb, ra);
            if (seen == rb) return;
            rb = seen;
        } else {
            const uint32_t seen = AtomicCas(parent + ra, ra, rb);
            if (seen == ra) return;
            ra = seen;
        }
    }
}

/// Hooks the rock particle of creation id `id` to its lower neighbours that are still rock and,
/// when it touched an anchor, to the ground.
STRATA_HD inline void ComponentHookAt(int id, RockBonds b, uint32_t* parent) {
    const uint32_t v = uint32_t(id) + 1;
    if (AtomicLoad(parent + v) == kNoNode) return;
    if (b.anchored[id]) Unite(v, 0u, parent);
    for (int a = 0; a < 3; ++a) {
        const uint32_t w = b.lower[3 * size_t(id) + a];
        if (w != kNoNode && AtomicLoad(parent + w) != kNoNode) Unite(v, w, parent);
    }
}

/// After every hook: the node points straight at its root (a plain walk, paths already halved).
STRATA_HD inline void ComponentRootAt(int id, uint32_t* parent) {
    const uint32_t v = uint32_t(id) + 1;
    uint32_t x = AtomicLoad(parent + v);
    if (x == kNoNode) return;
    for (uint32_t next; (next = AtomicLoad(parent + x)) != x;) x = next;
    AtomicStore(parent + v, x);
}

/// The label by creation id (a body's is its root's creation id, the smallest of its particles)
/// and the counts ([0] bodies, [1] body particles).
STRATA_HD inline void ComponentLabelAt(int i, const ParticleView& p, const uint32_t* parent,
                                       uint32_t* label, int* counts) {
    const uint32_t id = p.id[i];
    const uint32_t root = parent[id + 1];
    if (root == kNoNode || KindOf(p.pos[i]) == int(ParticleKind::Boundary)) {
        label[id] = kNotRock;
    } else if (root == 0u) {
        label[id] = kTerrainLabel;
    } else {
        label[id] = root - 1;
        AtomicIncrement(counts + 1);
        if (root == id + 1) AtomicIncrement(counts);
    }
}

/// One body as the host sees it.
struct RockBody {
    uint32_t label = 0;  ///< the smallest creation id of its particles
    int particles = 0;
};

/// A labelling on the host: per particle (by creation id) kNotRock, kTerrainLabel or its body's
/// label, and the bodies by increasing label.
struct RockComponents {
    RockComponentCounts counts;
    std::vector<uint32_t> labelById;
    std::vector<RockBody> bodies;
};

/// A labelling's body particles only: creation ids ascending, each with its body's label.
struct RockBodyMembers {
    std::vector<uint32_t> ids, labels;
};

/// The bodies of a labelling, by increasing label.
std::vector<RockBody> BodiesOf(const std::vector<uint32_t>& labelById);

}  // namespace strata

// The rock's connected components (cuda/rock_components.h) against a serial breadth-first
// region growing on random rock lattices, on the CPU, on CUDA, and through the Simulation API.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

#include "cuda/simulation.h"
#include "src/common/error.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

constexpr float kSpacing = 0.1f;                 // rock lattice spacing d
constexpr float kWallSpacing = 1.5f * kSpacing;  // fluid lattice, which the walls are on

enum class Cell : uint8_t { Empty, Rock, Fixed };

/// A random rock field on an nx x ny x nz lattice and the particles made from it.
struct Field {
    int nx = 0, ny = 0, nz = 0;
    bool periodicX = false, periodicY = false;
    std::vector<Cell> cell;
    std::vector<int> particleOf;  ///< creation id of each voxel's rock particle, -1 for none
    HostParticles particles;
    size_t Index(int i, int j, int k) const { return (size_t(k) * ny + j) * nx + i; }
};

/// Occupancy `density` (rock), a quarter of the bottom layer fixed rock and 1 % fixed rock
/// elsewhere; water and dissolved particles in some empty voxels (neither takes part); a wall
/// on the fluid lattice (1.5 d, offset from the rock's) beyond x = 0 unless x is periodic. The
/// particles are created in a random order, so the smallest creation id of a body is not its first
/// voxel.
Field MakeField(uint32_t seed, float density, bool periodicX, bool periodicY) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::uniform_int_distribution<int> size(9, 16);  // periodic axes need 3 cells of h = 3 d
    Field f;
    f.nx = size(rng);
    f.ny = size(rng);
    f.nz = size(rng);
    f.periodicX = periodicX;
    f.periodicY = periodicY;
    f.cell.assign(size_t(f.nx) * f.ny * f.nz, Cell::Empty);
    for (int k = 0; k < f.nz; ++k)
        for (int j = 0; j < f.ny; ++j)
            for (int i = 0; i < f.nx; ++i) {
                if (u(rng) >= density) continue;
                const bool fixed = k == 0 ? u(rng) < 0.25f : u(rng) < 0.01f;
                f.cell[f.Index(i, j, k)] = fixed ? Cell::Fixed : Cell::Rock;
            }
    struct Candidate {
        Vec3 x;
        ParticleKind kind;
        float e0;
        size_t voxel;
    };
    std::vector<Candidate> all;
    for (int k = 0; k < f.nz; ++k)
        for (int j = 0; j < f.ny; ++j)
            for (int i = 0; i < f.nx; ++i) {
                const Vec3 x{(i + 0.5f) * kSpacing, (j + 0.5f) * kSpacing, (k + 0.5f) * kSpacing};
                const size_t v = f.Index(i, j, k);
                if (f.cell[v] != Cell::Empty) {
                    const bool fixed = f.cell[v] == Cell::Fixed;
                    all.push_back(
                        {x, ParticleKind::Solute, fixed ? kFixedRockActivation : u(rng), v});
                } else if (u(rng) < 0.3f) {
                    all.push_back({x, u(rng) < 0.3f ? ParticleKind::Dissolved : ParticleKind::Fluid,
                                   0.0f, v});
                }
            }
    if (!periodicX) {
        const float dw = kWallSpacing;
        for (float z = 0.5f * dw; z < f.nz * kSpacing; z += dw)
            for (float y = 0.5f * dw; y < f.ny * kSpacing; y += dw)
                all.push_back({{-0.5f * dw, y, z}, ParticleKind::Boundary, 0.0f, size_t(-1)});
    }
    std::shuffle(all.begin(), all.end(), rng);
    f.particleOf.assign(f.cell.size(), -1);
    for (const Candidate& c : all) {
        if (c.kind == ParticleKind::Solute) f.particleOf[c.voxel] = int(f.particles.size());
        f.particles.Add(c.x, c.kind, 0, c.e0);
    }
    return f;
}

/// The labels by creation id from a serial region growing on the lattice: breadth-first from
/// every anchored voxel (fixed rock, or rock whose cube touches a wall particle's, by brute
/// force) through face neighbours (wrapping on periodic axes), then from each remaining rock
/// voxel, labelling each body by its smallest creation id.
std::vector<uint32_t> SerialLabels(const Field& f) {
    const HostParticles& p = f.particles;
    const ComponentParams reach = FaceConnectedRock(kSpacing, kWallSpacing);
    std::vector<uint32_t> label(p.size(), kNotRock);
    std::vector<uint8_t> seen(f.cell.size(), 0);
    auto neighbours = [&](size_t v, auto&& visit) {
        const int i = int(v % f.nx), j = int(v / f.nx % f.ny), k = int(v / (size_t(f.nx) * f.ny));
        const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const auto& o : d) {
            int a = i + o[0], b = j + o[1];
            const int c = k + o[2];
            if (f.periodicX) a = (a + f.nx) % f.nx;
            if (f.periodicY) b = (b + f.ny) % f.ny;
            if (a < 0 || b < 0 || c < 0 || a >= f.nx || b >= f.ny || c >= f.nz) continue;
            const size_t w = f.Index(a, b, c);
            if (f.cell[w] != Cell::Empty) visit(w);
        }
    };
    auto touchesWall = [&](size_t v) {
        const Vec3 x = Xyz(p.pos[size_t(f.particleOf[v])]);
        for (size_t n = 0; n < p.size(); ++n) {
            if (KindOf(p.pos[n]) != int(ParticleKind::Boundary)) continue;
            const Vec3 d = x - Xyz(p.pos[n]);
            if (std::fabs(d.x) <= reach.wallReach && std::fabs(d.y) <= reach.wallReach &&
                std::fabs(d.z) <= reach.wallReach)
                return true;
        }
        return false;
    };
    std::deque<size_t> queue;
    for (size_t v = 0; v < f.cell.size(); ++v)
        if (f.cell[v] == Cell::Fixed || (f.cell[v] == Cell::Rock && touchesWall(v))) {
            seen[v] = 1;
            queue.push_back(v);
        }
    while (!queue.empty()) {
        const size_t v = queue.front();
        queue.pop_front();
        label[size_t(f.particleOf[v])] = kTerrainLabel;
        neighbours(v, [&](size_t w) {
            if (!seen[w]) seen[w] = 1, queue.push_back(w);
        });
    }
    for (size_t s = 0; s < f.cell.size(); ++s) {
        if (f.cell[s] == Cell::Empty || seen[s]) continue;
        std::vector<size_t> body{s};
        seen[s] = 1;
        for (size_t q = 0; q < body.size(); ++q)
            neighbours(body[q], [&](size_t w) {
                if (!seen[w]) seen[w] = 1, body.push_back(w);
            });
        uint32_t smallest = kTerrainLabel;
        for (size_t v : body) smallest = std::min(smallest, uint32_t(f.particleOf[v]));
        for (size_t v : body) label[size_t(f.particleOf[v])] = smallest;
    }
    return label;
}

SimulationConfig ConfigFor(const Field& f, Backend backend) {
    const Box domain{{0, 0, 0}, {f.nx * kSpacing, f.ny * kSpacing, f.nz * kSpacing}};
    SimulationConfig config;
    config.backend = backend;
    config.sph = MakeSphParams(kWallSpacing, 1.0f, domain);
    config.sph.periodicX = f.periodicX;
    config.sph.periodicY = f.periodicY;
    config.dissolution.soluteSpacing = kSpacing;
    return config;
}

RockComponents Label(const Field& f, Backend backend) {
    Simulation sim(ConfigFor(f, backend), f.particles);
    const RockComponentCounts counts = sim.LabelRock();
    RockComponents c = sim.RockLabels();
    EXPECT_EQ(c.counts.bodies, counts.bodies);
    return c;
}

// 100 fields at densities around the site-percolation threshold of the simple cubic lattice
// (p_c = 0.3116), a third of them periodic in x, in y or in both.
TEST(RockComponents, SamePartitionAsSerialRegionGrowingOn100RandomFields) {
    const float densities[] = {0.2f, 0.28f, 0.31f, 0.34f, 0.5f};
    int bodiesSeen = 0, fields = 0;
    for (uint32_t seed = 0; seed < 100; ++seed) {
        const float density = densities[seed % 5];
        const bool px = seed % 6 == 1 || seed % 6 == 3, py = seed % 6 == 2 || seed % 6 == 3;
        const Field f = MakeField(1000 + seed, density, px, py);
        const RockComponents got = Label(f, Backend::Cpu);
        const std::vector<uint32_t> want = SerialLabels(f);
        ASSERT_EQ(got.labelById, want) << "seed " << seed << " density " << density;
        const std::vector<RockBody> bodies = BodiesOf(want);
        int particles = 0;
        for (const RockBody& b : bodies) particles += b.particles;
        EXPECT_EQ(got.counts.bodies, int(bodies.size())) << "seed " << seed;
        EXPECT_EQ(got.counts.bodyParticles, particles) << "seed " << seed;
        bodiesSeen += int(bodies.size());
        ++fields;
    }
    EXPECT_EQ(fields, 100);
    EXPECT_GT(bodiesSeen, 500);  // the fields hold many bodies, not only terrain
}

TEST(RockComponents, LabelsDoNotDependOnTheThreadCount) {
    const Field f = MakeField(77, 0.31f, true, false);
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const RockComponents one = Label(f, Backend::Cpu);
    omp_set_num_threads(std::max(threads, 4));  // oversubscribed: more interleavings
    const RockComponents many = Label(f, Backend::Cpu);
    omp_set_num_threads(threads);
    EXPECT_EQ(one.labelById, many.labelById);
    EXPECT_GT(one.counts.bodies, 0);
}

TEST(RockComponents, CudaMatchesCpu) {
    std::string why;
    if (!CudaUsable(&why)) GTEST_SKIP() << "no usable GPU, CUDA labelling not checked: " << why;
    for (uint32_t seed = 0; seed < 10; ++seed) {
        const Field f =
            MakeField(500 + seed, seed % 2 ? 0.31f : 0.5f, seed % 3 == 0, seed % 4 == 0);
        EXPECT_EQ(Label(f, Backend::Cuda).labelById, Label(f, Backend::Cpu).labelById)
            << "seed " << seed;
    }
}

// A bed on fixed rock; a 2 x 2 x 2 block floating one voxel above it; a voxel touching the bed
// only along an edge; a lone voxel apart. Face-connected rock: three bodies.
TEST(RockComponents, PiecesOffTheFixedRockAreBodiesAndAnEdgeDoesNotHold) {
    HostParticles p;
    auto add = [&](int i, int j, int k, bool fixed) {
        p.Add({(i + 0.5f) * kSpacing, (j + 0.5f) * kSpacing, (k + 0.5f) * kSpacing},
              ParticleKind::Solute, 0, fixed ? kFixedRockActivation : 1.0f);
    };
    for (int j = 1; j < 11; ++j)
        for (int i = 1; i < 11; ++i) add(i, j, 0, true), add(i, j, 1, false), add(i, j, 2, false);
    for (int k = 4; k < 6; ++k)
        for (int j = 4; j < 6; ++j)
            for (int i = 4; i < 6; ++i) add(i, j, k, false);
    const uint32_t edge = uint32_t(p.size());
    add(11, 5, 3, false);
    const uint32_t lone = uint32_t(p.size());
    add(2, 2, 6, false);
    Field f;
    f.nx = f.ny = 12;
    f.nz = 8;
    Simulation sim(ConfigFor(f, Backend::Cpu), p);
    EXPECT_TRUE(sim.RockDissolvedSinceLabel());
    EXPECT_TRUE(sim.RockLabels().labelById.empty());  // none before the first labelling
    const RockComponentCounts counts = sim.LabelRock();
    EXPECT_FALSE(sim.RockDissolvedSinceLabel());
    EXPECT_EQ(counts.bodies, 3);
    EXPECT_EQ(counts.bodyParticles, 10);
    const RockComponents c = sim.RockLabels();
    ASSERT_EQ(c.bodies.size(), 3u);
    EXPECT_EQ(c.bodies[0].label, 300u);
    EXPECT_EQ(c.bodies[0].particles, 8);
    EXPECT_EQ(c.bodies[1].label, edge);
    EXPECT_EQ(c.bodies[2].label, lone);
    EXPECT_EQ(c.labelById[0], kTerrainLabel);  // fixed rock
    EXPECT_EQ(c.labelById[1], kTerrainLabel);  // rock on it
}

TEST(RockComponents, RockOnFixedRockIsTerrain) {
    HostParticles p;
    for (int i = 0; i < 5; ++i)
        p.Add({(i + 0.5f) * kSpacing, 0.05f, 0.05f}, ParticleKind::Solute, 0,
              i == 0 ? kFixedRockActivation : 1.0f);
    Field f;
    f.nx = 6;
    f.ny = f.nz = 1;
    Simulation sim(ConfigFor(f, Backend::Cpu), p);
    EXPECT_EQ(sim.LabelRock().bodies, 0);
    EXPECT_EQ(sim.RockLabels().labelById, std::vector<uint32_t>(5, kTerrainLabel));
}

// A pillar on fixed rock in still water, hard (E0 = 1e30) but for one particle of E0 = 0 near
// its foot, which dissolves within a few steps at Z = 20 m/s: the step loop is told that a new
// labelling is due, and the pillar above the cut is a body.
/// A pillar on a bed, its neck weak: once it dissolves the top three particles are a body.
void CheckPillarNeckDissolving(Backend backend) {
    const Box domain{{0, 0, 0}, {0.8f, 0.8f, 0.8f}};
    HostParticles p;
    AddLattice(p, {{0, 0, 0}, {0.8f, 0.8f, 0.1f}}, kSpacing, ParticleKind::Solute, 0,
               kFixedRockActivation);
    const Vec3 axis{0.35f, 0.35f, 0.0f};
    auto inPillar = [&](Vec3 x) {
        return std::fabs(x.x - axis.x) < 0.01f && std::fabs(x.y - axis.y) < 0.01f;
    };
    const uint32_t neck = uint32_t(p.size()) + 1;
    for (int k = 1; k < 6; ++k)
        p.Add({axis.x, axis.y, (k + 0.5f) * kSpacing}, ParticleKind::Solute, 0,
              k == 2 ? 0.0f : 1e30f);
    AddLattice(p, {{0, 0, 0.1f}, {0.8f, 0.8f, 0.7f}}, kSpacing, ParticleKind::Fluid, -1, 0.0f,
               [&](Vec3 x) { return !inPillar(x); });
    SimulationConfig config;
    config.sph = MakeSphParams(kSpacing, 1.0f, domain);
    config.dissolution.soluteSpacing = kSpacing;
    config.dissolution.rate = 20.0f;
    config.backend = backend;
    Simulation sim(config, p);
    EXPECT_TRUE(sim.RockGoneById().empty());  // nothing to compare with before RockLeftById
    EXPECT_EQ(sim.LabelRock().bodies, 0);
    EXPECT_TRUE(sim.RockBodyMembersById().ids.empty());
    ASSERT_FALSE(sim.RockDissolvedSinceLabel());
    const std::vector<uint8_t> leftAtStart = sim.RockLeftById();
    EXPECT_EQ(leftAtStart[neck], 1);
    for (int s = 0; s < 400 && sim.ActiveCount() == int(p.size()); ++s) sim.Step();
    ASSERT_LT(sim.ActiveCount(), int(p.size())) << "the neck did not dissolve in 400 steps";
    EXPECT_TRUE(sim.RockDissolvedSinceLabel());
    EXPECT_EQ(sim.ActiveCount(), int(p.size()) - 1);
    const RockComponentCounts counts = sim.LabelRock();
    EXPECT_FALSE(sim.RockDissolvedSinceLabel());
    EXPECT_EQ(counts.bodies, 1);
    EXPECT_EQ(counts.bodyParticles, 3);
    const RockComponents c = sim.RockLabels();
    EXPECT_EQ(c.labelById[neck], kNotRock);
    EXPECT_EQ(c.labelById[neck - 1], kTerrainLabel);
    for (uint32_t id = neck + 1; id < neck + 4; ++id) EXPECT_EQ(c.labelById[id], neck + 1);
    // The body particles alone, and the rock gone since the look at the start: the neck, once.
    const RockBodyMembers members = sim.RockBodyMembersById();
    EXPECT_EQ(members.ids, (std::vector<uint32_t>{neck + 1, neck + 2, neck + 3}));
    EXPECT_EQ(members.labels, std::vector<uint32_t>(3, neck + 1));
    EXPECT_EQ(sim.RockGoneById(), std::vector<uint32_t>{neck});
    EXPECT_TRUE(sim.RockGoneById().empty());
    // What the loose-rock pass reads instead of a snapshot: the rock left and the positions of
    // chosen particles by id (the dissolved neck among them, sorted out of the active range).
    const HostParticles now = sim.Snapshot();
    const std::vector<uint8_t> left = sim.RockLeftById();
    ASSERT_EQ(left.size(), now.size());
    for (size_t id = 0; id < now.size(); ++id)
        ASSERT_EQ(left[id],
                  KindOf(now.pos[id]) == int(ParticleKind::Solute) && now.dissolvedAt[id] < 0.0f)
            << "id " << id;
    EXPECT_EQ(left[neck], 0);
    EXPECT_EQ(left[neck + 1], 1);
    const std::vector<uint32_t> ids = {neck + 3, neck, 0, uint32_t(now.size() - 1)};
    const std::vector<Vec4> at = sim.PositionsById(ids);
    ASSERT_EQ(at.size(), ids.size());
    for (size_t k = 0; k < ids.size(); ++k) {
        EXPECT_EQ(at[k].x, now.pos[ids[k]].x);
        EXPECT_EQ(at[k].y, now.pos[ids[k]].y);
        EXPECT_EQ(at[k].z, now.pos[ids[k]].z);
        EXPECT_EQ(at[k].w, now.pos[ids[k]].w);
    }
    EXPECT_THROW(sim.PositionsById({uint32_t(now.size())}), Error);
}

TEST(RockComponents, DissolvingThePillarsNeckMakesTheTopABody) {
    CheckPillarNeckDissolving(Backend::Cpu);
}

TEST(RockComponents, DissolvingThePillarsNeckMakesTheTopABodyOnCuda) {
    std::string why;
    if (!CudaUsable(&why)) GTEST_SKIP() << "no usable GPU, CUDA pillar not checked: " << why;
    CheckPillarNeckDissolving(Backend::Cuda);
}

TEST(RockComponents, RefusesRockTooCoarseForTheNeighbourGrid) {
    HostParticles p;
    p.Add({0.05f, 0.05f, 0.05f}, ParticleKind::Solute, 0, 1.0f);
    SimulationConfig config;
    config.sph = MakeSphParams(kSpacing, 1.0f, {{0, 0, 0}, {1, 1, 1}});
    config.dissolution.soluteSpacing = 2.0f * kSpacing;
    Simulation sim(config, p);
    EXPECT_THROW(sim.LabelRock(), Error);
}

}  // namespace
}  // namespace strata

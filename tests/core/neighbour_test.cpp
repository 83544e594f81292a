// The cell-sorted neighbour search against an O(N^2) brute force, with and without periodicity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "cuda/neighbour_grid.h"
#include "cuda/simulation.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

std::vector<int> BruteForceCounts(const HostParticles& p, float h, const Box& domain,
                                  bool periodicX, bool periodicY, bool periodicZ) {
    std::vector<int> counts(p.size(), 0);
    const float lx = domain.hi.x - domain.lo.x, ly = domain.hi.y - domain.lo.y,
                lz = domain.hi.z - domain.lo.z;
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = 0; j < p.size(); ++j) {
            if (i == j) continue;
            float dx = p.pos[i].x - p.pos[j].x, dy = p.pos[i].y - p.pos[j].y,
                  dz = p.pos[i].z - p.pos[j].z;
            if (periodicX) dx -= lx * std::round(dx / lx);
            if (periodicY) dy -= ly * std::round(dy / ly);
            if (periodicZ) dz -= lz * std::round(dz / lz);
            counts[i] += dx * dx + dy * dy + dz * dz < h * h;
        }
    return counts;
}

void CheckAgainstBruteForce(bool periodic, bool periodicZ = false) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const Box domain{{0, 0, 0}, {1.0f, 0.8f, 0.6f}};
    HostParticles p;
    for (int i = 0; i < 1500; ++i)
        p.Add({u(rng) * 0.999f, u(rng) * 0.799f, u(rng) * 0.599f},
              i % 5 == 0 ? ParticleKind::Solute : ParticleKind::Fluid);
    SimulationConfig config;
    config.sph = MakeSphParams(0.05f, 1.0f, domain);
    config.sph.periodicX = config.sph.periodicY = periodic;
    config.sph.periodicZ = periodicZ;
    Simulation sim(config, p);
    const std::vector<int> fast = sim.NeighbourCounts();  // indexed by creation id
    const std::vector<int> brute =
        BruteForceCounts(p, config.sph.supportRadius, domain, periodic, periodic, periodicZ);
    EXPECT_EQ(fast, brute);
    double mean = 0;
    for (int c : brute) mean += c;
    EXPECT_GT(mean / brute.size(), 5.0);  // the test exercises real neighbourhoods
}

TEST(NeighbourGrid, MatchesBruteForce) { CheckAgainstBruteForce(false); }
TEST(NeighbourGrid, MatchesBruteForcePeriodic) { CheckAgainstBruteForce(true); }
TEST(NeighbourGrid, MatchesBruteForcePeriodicOnAllThreeAxes) { CheckAgainstBruteForce(true, true); }

/// The cells and ranges the engine builds, made here on the host for a set of points.
struct HostGrid {
    GridSpec spec{};
    std::vector<Vec3> sorted;
    std::vector<uint32_t> start, end;
    GridView View() const { return {spec, start.data(), end.data()}; }
};

HostGrid MakeHostGrid(const std::vector<Vec3>& points, const Box& domain, float cell,
                      bool periodic) {
    HostGrid g;
    g.spec.origin = domain.lo;
    g.spec.extent = domain.hi - domain.lo;
    g.spec.nx = int(std::floor(g.spec.extent.x / cell));
    g.spec.ny = int(std::floor(g.spec.extent.y / cell));
    g.spec.nz = int(std::floor(g.spec.extent.z / cell));
    g.spec.cellSize = {g.spec.extent.x / float(g.spec.nx), g.spec.extent.y / float(g.spec.ny),
                       g.spec.extent.z / float(g.spec.nz)};
    g.spec.periodicX = g.spec.periodicY = periodic;
    g.spec.periodicZ = false;
    std::vector<size_t> order(points.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return g.spec.KeyOf(points[a]) < g.spec.KeyOf(points[b]);
    });
    g.start.assign(g.spec.CellCount(), kEmptyCell);
    g.end.assign(g.spec.CellCount(), 0);
    for (size_t k = 0; k < order.size(); ++k) {
        g.sorted.push_back(points[order[k]]);
        const uint32_t key = g.spec.KeyOf(points[order[k]]);
        if (g.start[key] == kEmptyCell) g.start[key] = uint32_t(k);
        g.end[key] = uint32_t(k + 1);
    }
    return g;
}

/// The face filter's cell walk (ForEachCellWithin) finds every point within a radius of
/// several cells exactly once, at its nearest periodic image, also where the radius spans more
/// than half a periodic axis (which would otherwise visit cells twice through two images).
void CheckWideLoop(float radius, bool periodic) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const Box domain{{0, 0, 0}, {1.0f, 0.8f, 0.6f}};
    std::vector<Vec3> points;
    for (int i = 0; i < 800; ++i)
        points.push_back({u(rng) * 0.999f, u(rng) * 0.799f, u(rng) * 0.599f});
    const HostGrid g = MakeHostGrid(points, domain, 0.1f, periodic);
    const Vec3 cell = g.spec.cellSize;
    const int reach = int(std::ceil(radius / std::min({cell.x, cell.y, cell.z})));
    const Vec3 l = domain.hi - domain.lo;
    size_t found = 0;
    for (const Vec3& x : g.sorted) {
        std::vector<int> visits(g.sorted.size(), 0);
        std::vector<float> r2Seen(g.sorted.size(), 0.0f);
        ForEachCellWithin(g.View(), x, reach, [&](uint32_t key, Vec3 shift, int, int, int) {
            if (g.start[key] == kEmptyCell) return;
            for (uint32_t j = g.start[key]; j < g.end[key]; ++j) {
                ++visits[j];
                r2Seen[j] = Norm2(x - (g.sorted[j] + shift));
            }
        });
        for (size_t j = 0; j < g.sorted.size(); ++j) {
            Vec3 r = x - g.sorted[j];
            if (periodic) {
                r.x -= l.x * std::round(r.x / l.x);
                r.y -= l.y * std::round(r.y / l.y);
            }
            const float r2 = Norm2(r);
            ASSERT_LE(visits[j], 1) << "point " << j << " met twice";
            if (r2 < radius * radius) {
                ASSERT_EQ(visits[j], 1) << "point " << j << " within the radius not met";
                // the image met is the nearest one wherever it lies within the loop's cells
                if (r2 < 0.99f * 0.09f) {
                    EXPECT_NEAR(r2Seen[j], r2, 1e-5f);
                }
                ++found;
            }
        }
    }
    EXPECT_GT(double(found) / double(g.sorted.size()), 20.0);  // real, wide neighbourhoods
}

TEST(NeighbourGrid, WideLoopFindsEveryPointWithinThreeCellsOnce) { CheckWideLoop(0.3f, false); }
TEST(NeighbourGrid, WideLoopFindsEveryPeriodicPointOnceAtItsNearestImage) {
    CheckWideLoop(0.3f, true);
}
TEST(NeighbourGrid, WideLoopWiderThanHalfAPeriodicAxisMeetsEachPointOnce) {
    CheckWideLoop(0.45f, true);  // 5 cells each way on axes of 10 and 8 cells
}

}  // namespace
}  // namespace strata

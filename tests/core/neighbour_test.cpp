// The cell-sorted neighbour search against an O(N^2) brute force, with and without periodicity.
#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace strata

// Same scene, same device: bitwise-identical particles. CPU vs CUDA within a stated tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "cuda/simulation.h"
#include "src/scene/lattice.h"

namespace strata {
namespace {

/// A small dam break with a dissolving block: exercises every pass of the step.
SimulationConfig SmallScene(Backend backend, PressureSolver solver, HostParticles& particles) {
    const float d = 0.05f;
    const Box domain{{0, 0, 0}, {2.0f, 0.4f, 1.0f}};
    AddLattice(particles, Box{{0, 0, 0}, {0.6f, 0.4f, 0.8f}}, d, ParticleKind::Fluid);
    AddLattice(particles, Box{{0.7f, 0.1f, 0}, {1.0f, 0.3f, 0.3f}}, d, ParticleKind::Solute, 0,
               0.0005f);
    WallFaces faces;
    faces.yLo = faces.yHi = false;
    AddBoxWalls(particles, domain, d, 2, faces);
    SimulationConfig c;
    c.backend = backend;
    c.sph = MakeSphParams(d, 4.0f, domain);
    c.sph.periodicY = true;
    c.sph.solver = solver;
    c.dissolution.soluteSpacing = d;
    // Soft rock, fast: faces recede ~1 m/s once wetted, so particles dissolve within the run.
    c.dissolution.rate = 1.0f;
    return c;
}

HostParticles RunSteps(Backend backend, int steps, PressureSolver solver) {
    HostParticles p;
    const SimulationConfig c = SmallScene(backend, solver, p);
    Simulation sim(c, p);
    for (int i = 0; i < steps; ++i) sim.Step();
    return sim.Snapshot();
}

template <class T>
bool BitwiseEqual(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// Every test runs with both pressure solvers (DFSPH adds iterative solves whose stopping test
/// is a reduction: it must be ordered for the iteration counts, and so the bits, to repeat).
class Determinism : public ::testing::TestWithParam<PressureSolver> {};

INSTANTIATE_TEST_SUITE_P(Solvers, Determinism,
                         ::testing::Values(PressureSolver::Wcsph, PressureSolver::Dfsph),
                         [](const auto& info) {
                             return std::string(PressureSolverName(info.param));
                         });

TEST_P(Determinism, SameSceneSameBitsOnCpu) {
    const HostParticles a = RunSteps(Backend::Cpu, 300, GetParam());
    const HostParticles b = RunSteps(Backend::Cpu, 300, GetParam());
    EXPECT_TRUE(BitwiseEqual(a.pos, b.pos));
    EXPECT_TRUE(BitwiseEqual(a.vel, b.vel));
    EXPECT_TRUE(BitwiseEqual(a.energy, b.energy));
    EXPECT_TRUE(BitwiseEqual(a.dissolvedAt, b.dissolvedAt));
    size_t dissolved = 0;
    for (float t : a.dissolvedAt) dissolved += t >= 0.0f;
    EXPECT_GT(dissolved, 0u) << "the scene should exercise dissolution; max energy "
                             << *std::max_element(a.energy.begin(), a.energy.end());
}

TEST_P(Determinism, SameSceneSameBitsOnCuda) {
    if (!CudaUsable()) GTEST_SKIP() << "no usable CUDA device: GPU determinism not checked here";
    const HostParticles a = RunSteps(Backend::Cuda, 300, GetParam());
    const HostParticles b = RunSteps(Backend::Cuda, 300, GetParam());
    EXPECT_TRUE(BitwiseEqual(a.pos, b.pos));
    EXPECT_TRUE(BitwiseEqual(a.vel, b.vel));
    EXPECT_TRUE(BitwiseEqual(a.energy, b.energy));
}

/// Position difference between two snapshots of the same scene (creation order).
struct Divergence {
    double rms = 0.0, worst = 0.0;
    size_t worstId = 0;
};
Divergence Compare(const HostParticles& a, const HostParticles& b) {
    Divergence d;
    double sum2 = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        const double e = std::sqrt(Norm2(Xyz(a.pos[i]) - Xyz(b.pos[i])));
        sum2 += e * e;
        if (e > d.worst) d = {0.0, e, i};
    }
    d.rms = a.size() > 0 ? std::sqrt(sum2 / double(a.size())) : 0.0;
    return d;
}

/// CPU and CUDA agree after 100 steps: positions within 1e-4 of the spacing (RMS) and 1e-2
/// (max). They differ only by float rounding (nvcc contracts to FMA), which SPH amplifies.
/// The two run in lockstep so that a failure says where they parted: the step, its dt on each
/// backend, DFSPH's iteration counts and the particle furthest apart.
TEST_P(Determinism, CpuAndCudaAgree) {
    if (!CudaUsable()) GTEST_SKIP() << "no usable CUDA device: CPU/GPU agreement not checked here";
    const int steps = 100;
    const float d = 0.05f;
    HostParticles init;
    SimulationConfig cpuConfig = SmallScene(Backend::Cpu, GetParam(), init);
    SimulationConfig cudaConfig = cpuConfig;
    cudaConfig.backend = Backend::Cuda;
    Simulation cpu(cpuConfig, init), cuda(cudaConfig, init);
    Divergence last;
    int reported = 0;
    for (int step = 1; step <= steps; ++step) {
        cpu.Step();
        cuda.Step();
        const TimeStepStats &a = cpu.stats(), &b = cuda.stats();
        last = Compare(cpu.Snapshot(), cuda.Snapshot());
        const bool iterationsDiffer = a.densityIterations != b.densityIterations ||
                                      a.divergenceIterations != b.divergenceIterations;
        // Report the first few steps where the backends part (iterations, or > 1e-5 d apart).
        if ((iterationsDiffer || last.rms > 1e-5 * d) && reported < 8) {
            ++reported;
            std::printf(
                "  step %d: dt %.9g / %.9g s, density iterations %ld / %ld, divergence %ld / %ld, "
                "RMS %.3g m, max %.3g m (particle %zu, kind %d)\n",
                step, a.lastDt, b.lastDt, a.densityIterations, b.densityIterations,
                a.divergenceIterations, b.divergenceIterations, last.rms, last.worst, last.worstId,
                KindOf(init.pos[last.worstId]));
        }
    }
    std::printf("CPU vs CUDA (%s) after %d steps: RMS %.3g m, max %.3g m (spacing %.3g m)\n",
                PressureSolverName(GetParam()), steps, last.rms, last.worst, d);
    EXPECT_LT(last.rms, 1e-4 * d);
    EXPECT_LT(last.worst, 1e-2 * d);
}

}  // namespace
}  // namespace strata

// Same scene, same device: bitwise-identical particles. CPU vs CUDA within a stated tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "cuda/simulation.h"
#include "src/scene/lattice.h"
#include "tests/core/small_scene.h"

namespace strata {
namespace {

using test::SmallScene;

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

/// Position difference between two snapshots of the same scene (creation order), the
/// minimum image along the scene's periodic axes (a particle that wrapped in one run and not yet
/// in the other is a rounding's distance away, not the period's: the first versions of this
/// test read those as SmallScene's 0.4 m width).
struct Divergence {
    double rms = 0.0, worst = 0.0;
    size_t worstId = 0;
};
Divergence Compare(const HostParticles& a, const HostParticles& b, const SphParams& sph) {
    const Vec3 period = sph.domain.hi - sph.domain.lo;
    auto image = [](float r, float length, bool periodic) {
        return periodic ? float(double(r) - length * std::round(double(r) / length)) : r;
    };
    Divergence d;
    double sum2 = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        Vec3 r = Xyz(a.pos[i]) - Xyz(b.pos[i]);
        r.x = image(r.x, period.x, sph.periodicX);
        r.y = image(r.y, period.y, sph.periodicY);
        const double e = std::sqrt(Norm2(r));
        sum2 += e * e;
        if (e > d.worst) d = {0.0, e, i};
    }
    d.rms = a.size() > 0 ? std::sqrt(sum2 / double(a.size())) : 0.0;
    return d;
}

/// The scene with every fluid particle moved by one float ulp in x: a rounding's difference.
HostParticles Nudged(const HostParticles& p) {
    HostParticles n = p;
    for (Vec4& x : n.pos)
        if (KindOf(x) == int(ParticleKind::Fluid)) x.x = std::nextafter(x.x, 1e9f);
    return n;
}

/// How far a rounding-level difference grows in `steps` steps on the CPU: the scene against
/// itself nudged by one ulp.
Divergence RoundingSensitivity(PressureSolver solver, int steps) {
    HostParticles init;
    const SimulationConfig c = SmallScene(Backend::Cpu, solver, init);
    Simulation a(c, init), b(c, Nudged(init));
    for (int step = 0; step < steps; ++step) {
        a.Step();
        b.Step();
    }
    return Compare(a.Snapshot(), b.Snapshot(), c.sph);
}

/// What CPU/CUDA agreement can be asked for. WCSPH: a one-ulp nudge stays within 1e-4 d (RMS)
/// and 1e-3 d (max) over 100 steps (0.1 s; measured 7.8e-7 / 5.9e-6 m), so the backends, which
/// differ by rounding (nvcc contracts to FMA), must agree as closely. DFSPH amplifies rounding:
/// its iterative solves stop on a residual test (the iteration counts of the two runs part by one
/// or two from step 20) and clamp at zero, and its 100 steps of 5 ms reach the surge's impact on
/// the block: a one-ulp nudge on the CPU alone grows to 1.8e-4 m RMS by step 20 (0.1 s, 230x
/// WCSPH's at the same time) and 0.029 m RMS, 0.34 m at worst (a splash) by step 100. That is
/// the tolerance CPU/CUDA agreement is held to for DFSPH; here a guard that it stays bounded.
TEST_P(Determinism, RoundingLevelDifferencesStayBounded) {
    const float d = 0.05f;
    const Divergence n = RoundingSensitivity(GetParam(), 100);
    std::printf("CPU vs CPU nudged one ulp (%s) after 100 steps: RMS %.3g m, max %.3g m\n",
                PressureSolverName(GetParam()), n.rms, n.worst);
    if (GetParam() == PressureSolver::Wcsph) {
        EXPECT_LT(n.rms, 1e-4 * d);
        EXPECT_LT(n.worst, 1e-3 * d);
    } else {
        EXPECT_LT(n.rms, 2.0 * d);  // guard: no blow-up, the runs stay the same flow
        EXPECT_LT(n.worst, 20.0 * d);
    }
}

/// CPU and CUDA agree after 100 steps: WCSPH positions within 1e-4 of the spacing (RMS) and
/// 1e-2 (max); DFSPH within twice what a one-ulp nudge grows to on the CPU over the same steps
/// (RoundingLevelDifferencesStayBounded). The runs go in lockstep so that a failure says where
/// they parted: the step, its dt on each backend, DFSPH's iteration counts and the particle
/// furthest apart.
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
        last = Compare(cpu.Snapshot(), cuda.Snapshot(), cpuConfig.sph);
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
    if (GetParam() == PressureSolver::Wcsph) {
        EXPECT_LT(last.rms, 1e-4 * d);
        EXPECT_LT(last.worst, 1e-2 * d);
    } else {
        const Divergence rounding = RoundingSensitivity(GetParam(), steps);
        std::printf("CPU vs CPU nudged one ulp (dfsph): RMS %.3g m, max %.3g m\n", rounding.rms,
                    rounding.worst);
        EXPECT_LT(last.rms, 2.0 * rounding.rms + 1e-4 * d);
        EXPECT_LT(last.worst, 2.0 * rounding.worst + 1e-2 * d);
    }
}

}  // namespace
}  // namespace strata

// The CPU backend: EngineImpl compiled by the host compiler with OpenMP.
#include "engine_impl.h"
#include "exec_cpu.h"

namespace strata {

std::unique_ptr<StepEngine> MakeCpuEngine(const EngineConfig& config, const HostParticles& init) {
    return std::make_unique<EngineImpl<CpuExec>>(config, init);
}

size_t EngineBytes(size_t particles, size_t cells, PressureSolver solver, bool faceFilter) {
    // Two copies of the sorted arrays (pos, vel 16 B; rhoP 8 B; six 4-byte arrays), acc 16 B,
    // stats 8 B, four 4-byte sort arrays, and the sort's own scratch (CUB's radix sort keeps a
    // second key and value array in its temporary storage: 8 B); two 4-byte cell-range arrays
    // per cell. DFSPH adds the solve's inverse diagonal and k (4 B each), the residual (8 B)
    // and two copies of the k sums (8 B). The rock's components add three bonds, a parent and a
    // label (4 B each) and an anchor flag (1 B), made on first use. A face filter wider than
    // the kernel adds the cells' water sums (two 16-byte vectors per cell).
    size_t perParticle = 2 * (16 + 16 + 8 + 6 * 4) + 16 + 8 + 4 * 4 + 8 + 5 * 4 + 1;
    if (solver == PressureSolver::Dfsph) perParticle += 4 + 4 + 8 + 2 * 8;
    return particles * perParticle + cells * (faceFilter ? 8 + 32 : 8);
}

}  // namespace strata

// The CPU backend: EngineImpl compiled by the host compiler with OpenMP.
#include "engine_impl.h"
#include "exec_cpu.h"

namespace strata {

std::unique_ptr<StepEngine> MakeCpuEngine(const EngineConfig& config, const HostParticles& init) {
    return std::make_unique<EngineImpl<CpuExec>>(config, init);
}

size_t EngineBytes(size_t particles, size_t cells, PressureSolver solver, bool faceFilter,
                   bool rigidBodies) {
    // Two copies of the sorted arrays (pos, vel 16 B; rhoP, solidField 8 B; five 4-byte
    // arrays), acc 16 B,
    // stats 8 B, four 4-byte sort arrays, and the sort's own scratch (CUB's radix sort keeps a
    // second key and value array in its temporary storage: 8 B); two 4-byte cell-range arrays
    // per cell. DFSPH adds the solve's inverse diagonal and k (4 B each), the residual (8 B)
    // and two copies of the k sums (8 B). The rock's components add three bonds, a parent and a
    // label (4 B each) and an anchor flag (1 B), made on first use. A face filter wider than
    // the kernel adds the cells' water sums (two 16-byte vectors per cell). Rigid bodies add
    // two copies of each particle's body (4 B) and offset (16 B), the fluid's force on it
    // (16 B), the index of each creation id (4 B) and the loose-rock pass's rock-left flag and
    // gone list (1 + 4 B).
    size_t perParticle = 2 * (16 + 16 + 8 + 8 + 5 * 4) + 16 + 8 + 4 * 4 + 8 + 5 * 4 + 1;
    if (solver == PressureSolver::Dfsph) perParticle += 4 + 4 + 8 + 2 * 8;
    if (rigidBodies) perParticle += 2 * (4 + 16) + 16 + 4 + 1 + 4;
    return particles * perParticle + cells * (faceFilter ? 8 + 32 : 8);
}

}  // namespace strata

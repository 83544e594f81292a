// The CPU backend: EngineImpl compiled by the host compiler with OpenMP.
#include "engine_impl.h"
#include "exec_cpu.h"

namespace strata {

std::unique_ptr<StepEngine> MakeCpuEngine(const EngineConfig& config, const HostParticles& init) {
    return std::make_unique<EngineImpl<CpuExec>>(config, init);
}

size_t EngineBytes(size_t particles, size_t cells) {
    // Two copies of the sorted arrays (pos, vel 16 B; rhoP 8 B; six 4-byte arrays), acc 16 B,
    // stats 8 B, four 4-byte sort arrays; two 4-byte cell-range arrays per cell.
    const size_t perParticle = 2 * (16 + 16 + 8 + 6 * 4) + 16 + 8 + 4 * 4;
    return particles * perParticle + cells * 8;
}

}  // namespace strata

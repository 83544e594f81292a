// Stand-ins used when the CUDA backend is not built: every call says so (never a silent stub).
#include "../src/common/error.h"
#include "cuda_runtime.h"
#include "engine.h"

namespace strata {
namespace {
[[noreturn]] void NotBuilt() {
    throw Error("--device cuda", "this strata was built without the CUDA backend (nvcc not found)");
}
}  // namespace

std::unique_ptr<StepEngine> MakeCudaEngine(const EngineConfig&, const HostParticles&) {
    NotBuilt();
}

namespace cuda_runtime {
void* Allocate(size_t) { NotBuilt(); }
void Free(void*) {}
void CopyToHost(void*, const void*, size_t) { NotBuilt(); }
void CopyFromHost(void*, const void*, size_t) { NotBuilt(); }
void CopyWithin(void*, const void*, size_t) { NotBuilt(); }
bool Usable(std::string* whyNot) {
    if (whyNot) *whyNot = "strata was built without the CUDA backend";
    return false;
}
std::string DeviceName() { return "none"; }
size_t FreeMemory() { return 0; }
}  // namespace cuda_runtime
}  // namespace strata

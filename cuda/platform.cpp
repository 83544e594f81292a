// Run-time backend selection and device descriptions.
#include "platform.h"

#include <omp.h>

#include "../src/common/error.h"
#include "cuda_runtime.h"

namespace strata {

bool CudaUsable(std::string* whyNot) { return cuda_runtime::Usable(whyNot); }

Backend ResolveBackend(const std::string& request) {
    if (request == "cpu") return Backend::Cpu;
    if (request == "cuda") {
        std::string why;
        if (!CudaUsable(&why)) throw Error("--device cuda", "CUDA is not usable: " + why);
        return Backend::Cuda;
    }
    if (request == "auto") return CudaUsable() ? Backend::Cuda : Backend::Cpu;
    throw UsageError("--device", "expected auto, cpu or cuda, got '" + request + "'");
}

const char* BackendName(Backend backend) { return backend == Backend::Cuda ? "cuda" : "cpu"; }

int CpuThreadCount() { return omp_get_max_threads(); }

std::string DeviceDescription(Backend backend) {
    if (backend == Backend::Cuda) return cuda_runtime::DeviceName();
    return "CPU (" + std::to_string(CpuThreadCount()) + " OpenMP threads)";
}

}  // namespace strata

// The CUDA backend: the same EngineImpl compiled by nvcc, kernels launched through CudaExec.
#include "engine_impl.h"
#include "exec_cuda.cuh"

namespace strata {

__global__ void FillKernel(uint32_t* p, uint32_t value, size_t n) {
    const size_t i = size_t(blockIdx.x) * blockDim.x + threadIdx.x;
    if (i < n) p[i] = value;
}

std::unique_ptr<StepEngine> MakeCudaEngine(const EngineConfig& config, const HostParticles& init) {
    return std::make_unique<EngineImpl<CudaExec>>(config, init);
}

}  // namespace strata

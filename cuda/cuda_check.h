// StrataCudaCheck: turns a CUDA error code into strata::Error naming the failed operation.
#pragma once

#include <cuda_runtime_api.h>

#include <string>

namespace strata {
void ThrowCudaError(cudaError_t code, const char* what);
/// A C++ type name as written (typeid(T).name() is mangled).
std::string DemangledName(const char* mangled);
inline void StrataCudaCheck(cudaError_t code, const char* what) {
    if (code != cudaSuccess) ThrowCudaError(code, what);
}
}  // namespace strata

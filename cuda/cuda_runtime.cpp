// CUDA memory and device queries (host code against the CUDA runtime; built with the backend).
#include "cuda_runtime.h"

#include <cuda_runtime_api.h>
#include <cxxabi.h>

#include <cstdlib>
#include <string>

#include "../src/common/error.h"
#include "cuda_check.h"

namespace strata {

void ThrowCudaError(cudaError_t code, const char* what) {
    throw Error("cuda", std::string(what) + " failed: " + cudaGetErrorString(code));
}

std::string DemangledName(const char* mangled) {
    int status = 0;
    char* name = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
    const std::string result = status == 0 && name != nullptr ? name : mangled;
    std::free(name);
    return result;
}

namespace cuda_runtime {

void* Allocate(size_t bytes) {
    void* p = nullptr;
    StrataCudaCheck(cudaMalloc(&p, bytes), "cudaMalloc");
    return p;
}
void Free(void* p) { cudaFree(p); }
void CopyToHost(void* dst, const void* src, size_t bytes) {
    StrataCudaCheck(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToHost), "copy to host");
}
void CopyFromHost(void* dst, const void* src, size_t bytes) {
    StrataCudaCheck(cudaMemcpy(dst, src, bytes, cudaMemcpyHostToDevice), "copy to device");
}
void CopyWithin(void* dst, const void* src, size_t bytes) {
    StrataCudaCheck(cudaMemcpy(dst, src, bytes, cudaMemcpyDeviceToDevice), "device copy");
}
bool Usable(std::string* whyNot) {
    int count = 0;
    const cudaError_t e = cudaGetDeviceCount(&count);
    if (e != cudaSuccess || count == 0) {
        if (whyNot) *whyNot = e != cudaSuccess ? cudaGetErrorString(e) : "no CUDA device found";
        return false;
    }
    return true;
}
std::string DeviceName() {
    cudaDeviceProp prop{};
    if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) return "CUDA device";
    return prop.name;
}

size_t FreeMemory() {
    size_t freeBytes = 0, total = 0;
    if (cudaMemGetInfo(&freeBytes, &total) != cudaSuccess) return 0;
    return freeBytes;
}

}  // namespace cuda_runtime
}  // namespace strata

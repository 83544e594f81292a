// Backend dispatch for DeviceBuffer's allocation and copies.
#include <cstdlib>
#include <cstring>
#include <new>

#include "cuda_runtime.h"
#include "device_buffer.h"

namespace strata::memory {

void* Allocate(Backend backend, size_t bytes) {
    if (backend == Backend::Cuda) return cuda_runtime::Allocate(bytes);
    void* p = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
    if (!p) throw std::bad_alloc();
    return p;
}
void Free(Backend backend, void* ptr) {
    if (backend == Backend::Cuda) {
        cuda_runtime::Free(ptr);
    } else {
        std::free(ptr);
    }
}
void CopyToHost(Backend backend, void* hostDst, const void* src, size_t bytes) {
    if (backend == Backend::Cuda) {
        cuda_runtime::CopyToHost(hostDst, src, bytes);
    } else {
        std::memcpy(hostDst, src, bytes);
    }
}
void CopyFromHost(Backend backend, void* dst, const void* hostSrc, size_t bytes) {
    if (backend == Backend::Cuda) {
        cuda_runtime::CopyFromHost(dst, hostSrc, bytes);
    } else {
        std::memcpy(dst, hostSrc, bytes);
    }
}
void CopyWithin(Backend backend, void* dst, const void* src, size_t bytes) {
    if (backend == Backend::Cuda) {
        cuda_runtime::CopyWithin(dst, src, bytes);
    } else {
        std::memmove(dst, src, bytes);
    }
}

}  // namespace strata::memory

// Thin wrappers over the CUDA runtime for memory.cpp and platform.cpp; no CUDA headers here.
#pragma once

#include <cstddef>
#include <string>

namespace strata::cuda_runtime {
void* Allocate(size_t bytes);
void Free(void* p);
void CopyToHost(void* dst, const void* src, size_t bytes);
void CopyFromHost(void* dst, const void* src, size_t bytes);
void CopyWithin(void* dst, const void* src, size_t bytes);
bool Usable(std::string* whyNot);
std::string DeviceName();
size_t FreeMemory();
}  // namespace strata::cuda_runtime

// DeviceBuffer<T>: a move-only array owned on one backend (host memory or cudaMalloc).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "platform.h"

namespace strata {

namespace memory {
void* Allocate(Backend backend, size_t bytes);
void Free(Backend backend, void* ptr);
/// Copies between host memory and memory owned by `backend`.
void CopyToHost(Backend backend, void* hostDst, const void* src, size_t bytes);
void CopyFromHost(Backend backend, void* dst, const void* hostSrc, size_t bytes);
void CopyWithin(Backend backend, void* dst, const void* src, size_t bytes);
}  // namespace memory

/// Owning buffer; copying is forbidden to prevent performance accidents (tiny-cuda-nn's rule).
template <class T>
class DeviceBuffer {
  public:
    DeviceBuffer() = default;
    DeviceBuffer(Backend backend, size_t count) : backend_(backend), count_(count) {
        if (count_ > 0) data_ = static_cast<T*>(memory::Allocate(backend_, count_ * sizeof(T)));
    }
    DeviceBuffer(Backend backend, const std::vector<T>& host) : DeviceBuffer(backend, host.size()) {
        Upload(host);
    }
    ~DeviceBuffer() { Release(); }
    DeviceBuffer(const DeviceBuffer&) = delete;
    DeviceBuffer& operator=(const DeviceBuffer&) = delete;
    DeviceBuffer(DeviceBuffer&& o) noexcept { *this = std::move(o); }
    DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
        if (this != &o) {
            Release();
            backend_ = o.backend_;
            data_ = std::exchange(o.data_, nullptr);
            count_ = std::exchange(o.count_, 0);
        }
        return *this;
    }

    T* data() { return data_; }
    const T* data() const { return data_; }
    size_t size() const { return count_; }
    Backend backend() const { return backend_; }

    void Upload(const std::vector<T>& host) {
        if (!host.empty())
            memory::CopyFromHost(backend_, data_, host.data(), host.size() * sizeof(T));
    }
    std::vector<T> Download(size_t count) const {
        std::vector<T> host(count);
        if (count > 0) memory::CopyToHost(backend_, host.data(), data_, count * sizeof(T));
        return host;
    }
    std::vector<T> Download() const { return Download(count_); }

  private:
    void Release() {
        if (data_) memory::Free(backend_, data_);
        data_ = nullptr;
        count_ = 0;
    }
    Backend backend_ = Backend::Cpu;
    T* data_ = nullptr;
    size_t count_ = 0;
};

}  // namespace strata

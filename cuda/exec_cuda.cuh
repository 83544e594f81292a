// CudaExec: kernel launch for EngineImpl's lambdas, CUB's stable radix sort and reductions.
#pragma once

#include <cstdlib>
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_reduce.cuh>
#include <typeinfo>

#include "cuda_check.h"
#include "device_buffer.h"
#include "platform.h"

namespace strata {

template <class F>
__global__ void ForEachKernel(int n, F f) {
    const int i = int(blockIdx.x) * int(blockDim.x) + int(threadIdx.x);
    if (i < n) f(i);
}

struct Vec2Max {
    __host__ __device__ Vec2 operator()(const Vec2& a, const Vec2& b) const {
        return {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y};
    }
};

__global__ void FillKernel(uint32_t* p, uint32_t value, size_t n);

inline bool SyncEachKernel() {
    static const bool on = [] {
        const char* v = std::getenv("STRATA_CUDA_SYNC");
        return v != nullptr && *v != '\0' && *v != '0';
    }();
    return on;
}

class CudaExec {
  public:
    static constexpr Backend kBackend = Backend::Cuda;
    static constexpr int kBlock = 128;

    /// A launch only reports launch errors; a fault inside the kernel surfaces at the next
    /// blocking copy, under that copy's name. STRATA_CUDA_SYNC=1 waits for every kernel and
    /// names the one that failed (by its lambda's type: the step function that launched it).
    template <class F>
    void For(int n, F f) {
        if (n <= 0) return;
        ForEachKernel<<<(n + kBlock - 1) / kBlock, kBlock>>>(n, f);
        StrataCudaCheck(cudaGetLastError(), "kernel launch");
        if (!SyncEachKernel()) return;
        const cudaError_t code = cudaDeviceSynchronize();
        if (code != cudaSuccess) ThrowCudaError(code, DemangledName(typeid(F).name()).c_str());
    }

    /// CUB's LSD radix sort is stable: the same permutation as CpuExec's counting sort.
    void SortPairs(const uint32_t* keysIn, uint32_t* keysOut, const uint32_t* valsIn,
                   uint32_t* valsOut, int n, uint32_t maxKey) {
        int bits = 1;
        while (bits < 32 && (uint64_t(1) << bits) <= maxKey) ++bits;
        size_t bytes = 0;
        StrataCudaCheck(cub::DeviceRadixSort::SortPairs(nullptr, bytes, keysIn, keysOut, valsIn,
                                                        valsOut, n, 0, bits),
                        "radix sort (size query)");
        Reserve(bytes);
        StrataCudaCheck(cub::DeviceRadixSort::SortPairs(temp_.data(), bytes, keysIn, keysOut,
                                                        valsIn, valsOut, n, 0, bits),
                        "radix sort");
    }

    Vec2 MaxReduce(const Vec2* v, int n) {
        if (n <= 0) return {0.0f, 0.0f};
        if (result_.size() == 0) result_ = DeviceBuffer<Vec2>(Backend::Cuda, 1);
        size_t bytes = 0;
        const Vec2 init{0.0f, 0.0f};
        StrataCudaCheck(
            cub::DeviceReduce::Reduce(nullptr, bytes, v, result_.data(), n, Vec2Max{}, init),
            "reduce (size query)");
        Reserve(bytes);
        StrataCudaCheck(
            cub::DeviceReduce::Reduce(temp_.data(), bytes, v, result_.data(), n, Vec2Max{}, init),
            "reduce");
        return result_.Download(1)[0];
    }

    /// CUB's device reduction: a fixed tiling without atomics, so run-to-run deterministic on
    /// one device (it may round differently from CpuExec::Sum).
    double Sum(const double* v, int n) {
        if (n <= 0) return 0.0;
        if (sum_.size() == 0) sum_ = DeviceBuffer<double>(Backend::Cuda, 1);
        size_t bytes = 0;
        StrataCudaCheck(cub::DeviceReduce::Sum(nullptr, bytes, v, sum_.data(), n),
                        "sum (size query)");
        Reserve(bytes);
        StrataCudaCheck(cub::DeviceReduce::Sum(temp_.data(), bytes, v, sum_.data(), n), "sum");
        return sum_.Download(1)[0];
    }

    void Fill(uint32_t* p, uint32_t value, size_t n) {
        if (n == 0) return;
        FillKernel<<<unsigned((n + 255) / 256), 256>>>(p, value, n);
        StrataCudaCheck(cudaGetLastError(), "fill");
    }

    int ReadInt(const int* p) {
        int v = 0;
        StrataCudaCheck(cudaMemcpy(&v, p, sizeof(int), cudaMemcpyDeviceToHost), "read scalar");
        return v;
    }
    /// Several counters in one transfer (one synchronisation instead of one each).
    void ReadInts(const int* p, int* out, int n) {
        StrataCudaCheck(cudaMemcpy(out, p, sizeof(int) * size_t(n), cudaMemcpyDeviceToHost),
                        "read scalars");
    }

  private:
    void Reserve(size_t bytes) {
        if (temp_.size() < bytes) temp_ = DeviceBuffer<char>(Backend::Cuda, bytes);
    }
    DeviceBuffer<char> temp_;
    DeviceBuffer<Vec2> result_;
    DeviceBuffer<double> sum_;
};

}  // namespace strata

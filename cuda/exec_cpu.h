// CpuExec: OpenMP parallel-for, a stable counting sort and ordered reductions for EngineImpl.
#pragma once

#include <algorithm>
#include <cstring>
#include <vector>

#include "platform.h"

namespace strata {

class CpuExec {
  public:
    static constexpr Backend kBackend = Backend::Cpu;

    template <class F>
    void For(int n, F f) {
#pragma omp parallel for schedule(static)
        for (int i = 0; i < n; ++i) f(i);
    }

    /// Stable counting sort of (key, value) pairs with keys in [0, maxKey]: the same
    /// permutation a stable radix sort gives, so both backends order particles identically.
    void SortPairs(const uint32_t* keysIn, uint32_t* keysOut, const uint32_t* valsIn,
                   uint32_t* valsOut, int n, uint32_t maxKey) {
        histogram_.assign(size_t(maxKey) + 2, 0u);
        for (int i = 0; i < n; ++i) ++histogram_[keysIn[i] + 1];
        for (size_t k = 1; k < histogram_.size(); ++k) histogram_[k] += histogram_[k - 1];
        for (int i = 0; i < n; ++i) {
            const uint32_t dst = histogram_[keysIn[i]]++;
            keysOut[dst] = keysIn[i];
            valsOut[dst] = valsIn[i];
        }
    }

    /// Component-wise maximum; max is exact and order-independent, so threads cannot change it.
    Vec2 MaxReduce(const Vec2* v, int n) {
        float mx = 0.0f, my = 0.0f;
#pragma omp parallel for reduction(max : mx, my) schedule(static)
        for (int i = 0; i < n; ++i) {
            mx = std::max(mx, v[i].x);
            my = std::max(my, v[i].y);
        }
        return {mx, my};
    }

    /// Sum in a fixed order: fixed-size chunks summed in parallel, then the chunk sums in
    /// sequence, so the result does not depend on the number of threads.
    double Sum(const double* v, int n) {
        constexpr int kChunk = 4096;
        const int chunks = (n + kChunk - 1) / kChunk;
        partial_.assign(size_t(chunks), 0.0);
#pragma omp parallel for schedule(static)
        for (int c = 0; c < chunks; ++c) {
            double s = 0.0;
            const int end = std::min(n, (c + 1) * kChunk);
            for (int i = c * kChunk; i < end; ++i) s += v[i];
            partial_[size_t(c)] = s;
        }
        double total = 0.0;
        for (double s : partial_) total += s;
        return total;
    }

    void Fill(uint32_t* p, uint32_t value, size_t n) { std::fill(p, p + n, value); }
    int ReadInt(const int* p) { return *p; }
    void ReadInts(const int* p, int* out, int n) { std::copy(p, p + n, out); }

  private:
    std::vector<uint32_t> histogram_;
    std::vector<double> partial_;
};

}  // namespace strata

// Relaxed integer atomics on either backend: the lock-free union-find of rock_components.h.
// Integer results do not depend on the order in which threads apply them (a minimum is a
// minimum), so code built on these stays deterministic; the core has no float atomics.
#pragma once

#include <cstdint>

#include "platform.h"

namespace strata {

/// A load that sees other threads' stores (no tearing, not cached in a register across a loop).
STRATA_HD inline uint32_t AtomicLoad(const uint32_t* p) {
#if defined(__CUDA_ARCH__)
    return *static_cast<const volatile uint32_t*>(p);
#else
    return __atomic_load_n(p, __ATOMIC_RELAXED);
#endif
}

STRATA_HD inline void AtomicStore(uint32_t* p, uint32_t value) {
#if defined(__CUDA_ARCH__)
    *static_cast<volatile uint32_t*>(p) = value;
#else
    __atomic_store_n(p, value, __ATOMIC_RELAXED);
#endif
}

/// Compare-and-swap: stores `desired` if *p == expected; returns the value *p held before.
STRATA_HD inline uint32_t AtomicCas(uint32_t* p, uint32_t expected, uint32_t desired) {
#if defined(__CUDA_ARCH__)
    return atomicCAS(p, expected, desired);
#else
    __atomic_compare_exchange_n(p, &expected, desired, false, __ATOMIC_RELAXED, __ATOMIC_RELAXED);
    return expected;  // on failure the builtin wrote the value it found there
#endif
}

STRATA_HD inline void AtomicMin(uint32_t* p, uint32_t value) {
#if defined(__CUDA_ARCH__)
    atomicMin(p, value);
#else
    uint32_t seen = __atomic_load_n(p, __ATOMIC_RELAXED);
    while (value < seen && !__atomic_compare_exchange_n(p, &seen, value, true, __ATOMIC_RELAXED,
                                                        __ATOMIC_RELAXED)) {
    }
#endif
}

}  // namespace strata

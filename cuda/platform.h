// Host/device qualifiers, the run-time backend choice, and small vector types shared by both
// compilers. Nothing here depends on the CUDA headers, so plain C++ translation units include it.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#if defined(__CUDACC__)
#define STRATA_HD __host__ __device__
#else
#define STRATA_HD
#endif

namespace strata {

/// Where the particle core runs. Chosen at run time (`--device auto|cpu|cuda`).
enum class Backend { Cpu, Cuda };

/// Parses "auto", "cpu" or "cuda". "auto" picks CUDA when it was built and a GPU is present.
/// Asking for "cuda" where it cannot run throws strata::Error (never a silent fallback).
Backend ResolveBackend(const std::string& request);
/// True when the CUDA backend was compiled in and at least one GPU answers.
bool CudaUsable(std::string* whyNot = nullptr);
/// Human-readable device name ("CPU: 2 OpenMP threads", "NVIDIA H100 80GB HBM3").
std::string DeviceDescription(Backend backend);
const char* BackendName(Backend backend);
/// OpenMP threads the CPU backend runs on.
int CpuThreadCount();

/// float3 without the CUDA headers; layout-identical on host and device. The host's one float
/// 3-vector too: render's vertices, normals and bounds (three packed floats, as OpenGL's vertex
/// arrays read them); double-precision algebra (rigid bodies) uses Eigen.
struct Vec3 {
    float x, y, z;

    /// Component `axis` (0, 1, 2: x, y, z), for code that loops over the axes.
    STRATA_HD float& operator[](int axis) { return axis == 0 ? x : axis == 1 ? y : z; }
    STRATA_HD float operator[](int axis) const { return axis == 0 ? x : axis == 1 ? y : z; }
};
STRATA_HD inline bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
/// 16-byte aligned 4-vector: positions and velocities are loaded with one 16-byte access.
struct alignas(16) Vec4 {
    float x, y, z, w;
};
struct alignas(8) Vec2 {
    float x, y;
};

STRATA_HD inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
STRATA_HD inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
STRATA_HD inline Vec3 operator*(float s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
STRATA_HD inline Vec3& operator+=(Vec3& a, Vec3 b) {
    a.x += b.x;
    a.y += b.y;
    a.z += b.z;
    return a;
}
STRATA_HD inline float Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
STRATA_HD inline float Norm2(Vec3 a) { return Dot(a, a); }
STRATA_HD inline Vec3 Xyz(Vec4 a) { return {a.x, a.y, a.z}; }
STRATA_HD inline Vec4 MakeVec4(Vec3 a, float w) { return {a.x, a.y, a.z, w}; }

/// Integer atomic increment on either backend. Integer sums do not depend on the order of the
/// additions, so counters stay deterministic (unlike float atomics, which the core never uses).
STRATA_HD inline void AtomicIncrement(int* counter) {
#if defined(__CUDA_ARCH__)
    atomicAdd(counter, 1);
#else
    __atomic_fetch_add(counter, 1, __ATOMIC_RELAXED);
#endif
}

/// The same, returning the count before: a slot in a list the threads append to (the slots'
/// order depends on the threads; a caller that needs a fixed order sorts the list).
STRATA_HD inline int AtomicFetchIncrement(int* counter) {
#if defined(__CUDA_ARCH__)
    return atomicAdd(counter, 1);
#else
    return __atomic_fetch_add(counter, 1, __ATOMIC_RELAXED);
#endif
}

}  // namespace strata

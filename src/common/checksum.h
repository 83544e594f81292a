// Checksums: CRC-32 (IEEE 802.3, zlib's) against corruption of checkpoints, FNV-1a 64 as a
// fingerprint of what a run was built from.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace strata {

/// CRC-32 of `bytes`, continuing from `crc` (0 to start): zlib's crc32, so a checkpoint's
/// checksum can be verified with any zlib.
uint32_t Crc32(std::string_view bytes, uint32_t crc = 0);

/// FNV-1a 64 of `size` bytes at `data`, continuing from `hash` (kFnvStart to start).
constexpr uint64_t kFnvStart = 0xcbf29ce484222325ull;
uint64_t Fnv1a64(const void* data, size_t size, uint64_t hash = kFnvStart);

}  // namespace strata

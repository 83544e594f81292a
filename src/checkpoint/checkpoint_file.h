// A checkpoint file: a simulation between two steps and what the run was (version, config), in a
// versioned, checksummed binary format written atomically.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cuda/simulation.h"
#include "src/common/version.h"

namespace strata {

/// Bumped whenever the layout below changes: a file of another format is refused, not guessed.
constexpr uint32_t kCheckpointFormat = 1;

struct Checkpoint {
    /// The build that wrote it (version and commit: refused by any other build).
    std::string strataVersion = StrataVersion();
    /// What the run was, as named texts (the caller's keys: config, options, backend, ...).
    std::vector<std::pair<std::string, std::string>> meta;
    SimulationState state;

    /// The value of `key` in meta, or "" when absent.
    std::string Meta(std::string_view key) const;
};

/// The file's bytes. Layout (little-endian): "STRATACK", u32 format, u32 0x01020304 (byte
/// order), u64 payload size, payload, u32 CRC-32 of everything before it. The payload: the
/// strata version stamp, the meta texts, the step statistics and flags, then the engine's arrays.
std::string EncodeCheckpoint(const Checkpoint& checkpoint);
/// Parses and checks `bytes` read from `file`: anything but a whole, uncorrupted checkpoint of
/// this format and this strata build (StrataVersion: version and commit; a short file, another
/// format, a checksum mismatch, particle arrays that are not one consistent particle set)
/// throws strata::Error(file, what).
Checkpoint DecodeCheckpoint(std::string_view bytes, const std::string& file);

/// Writes `checkpoint` to `path` atomically (temporary file, fsync, rename, fsync of the
/// folder): a kill at any moment leaves the previous checkpoint or the new one, whole.
void WriteCheckpoint(const std::string& path, const Checkpoint& checkpoint);
/// Reads and decodes `path` (DecodeCheckpoint's errors, or that it cannot be read).
Checkpoint ReadCheckpoint(const std::string& path);

}  // namespace strata

// Fuzz entry: checkpoint loading. Byte 0, bit 1 set: the version stamp is replaced by this
// build's (the stamp names the git commit, so a committed seed's could never pass the check);
// bit 0 set: the CRC-32 at the end is then recomputed ("resealed"), so that mutations reach the
// payload parser instead of the checksum test alone. The rest is the checkpoint file.
#include <cstring>
#include <string>

#include "src/checkpoint/checkpoint_file.h"
#include "src/common/checksum.h"
#include "src/common/error.h"
#include "tests/fuzz/fuzz_entries.h"

namespace strata::fuzz {

namespace {

constexpr size_t kPayloadSizeAt = 16;  // after "STRATACK", the format and the byte order mark
constexpr size_t kPayloadAt = 24;      // the payload opens with the stamp: u64 size, text

/// `file` with this build's stamp in place of its own and the payload size adjusted (as it is
/// where the stamp's size runs past the end).
void Restamp(std::string& file) {
    uint64_t size = 0;
    if (file.size() < kPayloadAt + sizeof size) return;
    std::memcpy(&size, file.data() + kPayloadAt, sizeof size);
    if (size > file.size() - kPayloadAt - sizeof size) return;
    const std::string stamp = StrataVersion();
    const uint64_t stampSize = stamp.size();
    std::string text(reinterpret_cast<const char*>(&stampSize), sizeof stampSize);
    file.replace(kPayloadAt, sizeof size + size_t(size), text + stamp);
    uint64_t payload = 0;
    std::memcpy(&payload, file.data() + kPayloadSizeAt, sizeof payload);
    payload += stampSize - size;  // modulo 2^64, as a mutated size may be anything
    std::memcpy(file.data() + kPayloadSizeAt, &payload, sizeof payload);
}

}  // namespace

std::string FuzzedCheckpointFile(std::string_view data) {
    if (data.empty()) return "";
    std::string file(data.substr(1));
    if (uint8_t(data[0]) & 2u) Restamp(file);
    if ((uint8_t(data[0]) & 1u) && file.size() >= 4) {
        const uint32_t crc = Crc32(std::string_view(file).substr(0, file.size() - 4));
        std::memcpy(file.data() + file.size() - 4, &crc, sizeof crc);
    }
    return file;
}

void FuzzCheckpoint(std::string_view data) {
    if (data.empty()) return;
    try {
        DecodeCheckpoint(FuzzedCheckpointFile(data), "fuzz.checkpoint");
    } catch (const Error&) {
        // a clear refusal
    }
}

}  // namespace strata::fuzz

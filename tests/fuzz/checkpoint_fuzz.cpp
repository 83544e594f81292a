// Fuzz entry: checkpoint loading. Byte 0, bit 0 set: the CRC-32 at the end of the rest is
// recomputed first ("resealed"), so that mutations reach the payload parser instead of the
// checksum test alone; the rest is the checkpoint file.
#include <cstring>
#include <string>

#include "src/checkpoint/checkpoint_file.h"
#include "src/common/checksum.h"
#include "src/common/error.h"
#include "tests/fuzz/fuzz_entries.h"

namespace strata::fuzz {

void FuzzCheckpoint(std::string_view data) {
    if (data.empty()) return;
    std::string file(data.substr(1));
    if ((uint8_t(data[0]) & 1u) && file.size() >= 4) {
        const uint32_t crc = Crc32(std::string_view(file).substr(0, file.size() - 4));
        std::memcpy(file.data() + file.size() - 4, &crc, sizeof crc);
    }
    try {
        DecodeCheckpoint(file, "fuzz.checkpoint");
    } catch (const Error&) {
        // a clear refusal
    }
}

}  // namespace strata::fuzz

// Fuzz entry: the raw .r16/.r32 decoder. Header: flags, width, height, then the doubles the
// flags ask for (cell size, vertical range, absurd height); the rest is the file.
#include <optional>

#include "src/common/error.h"
#include "src/terrain/raw_heightfield.h"
#include "tests/fuzz/fuzz_entries.h"
#include "tests/fuzz/fuzz_input.h"

namespace strata::fuzz {

namespace {
enum Flags : uint8_t {
    kR16 = 1,         // .r16, else .r32
    kCellSize = 2,    // a cell size double follows, else 1 m
    kRange = 4,       // a vertical range (two doubles) follows
    kAbsurd = 8,      // an absurd-height double follows, else the default
    kFitHeight = 16,  // the height is what the data holds at this width (a matching size)
    kUpperCase = 32,  // ".R16" / ".R32"
};
}  // namespace

void FuzzRaw(std::string_view data) {
    FuzzInput input(data);
    const uint8_t flags = input.Byte();
    const int width = input.Int16();
    int height = input.Int16();
    const double cellSize = flags & kCellSize ? input.Double() : 1.0;
    std::optional<HeightRange> range;
    if (flags & kRange) {
        const double lo = input.Double();
        range = HeightRange{lo, input.Double()};
    }
    const double absurd = flags & kAbsurd ? input.Double() : 20000.0;
    const std::string_view bytes = input.Rest();
    const size_t bytesPerCell = flags & kR16 ? 2 : 4;
    if (flags & kFitHeight && width > 0) height = int(bytes.size() / bytesPerCell / size_t(width));
    std::string path = flags & kR16 ? "fuzz.r16" : "fuzz.r32";
    if (flags & kUpperCase) path = flags & kR16 ? "fuzz.R16" : "fuzz.R32";
    try {
        DecodeRawHeightfield(bytes, path, width, height, cellSize, range, absurd);
    } catch (const Error&) {
        // a clear refusal
    }
}

}  // namespace strata::fuzz

// Fuzz entry: preset TOML text through ParsePreset, WriteEffectiveConfig and FormatParamTable.
#include "src/common/error.h"
#include "src/params/param_table.h"
#include "src/params/preset_io.h"
#include "tests/fuzz/fuzz_entries.h"

namespace strata::fuzz {

void FuzzPreset(std::string_view data) {
    try {
        const SceneConfig config = ParsePreset(data, "fuzz.toml");
        FormatParamTable(config);
        ParsePreset(WriteEffectiveConfig(config), "effective.toml");
    } catch (const Error&) {
        // a clear refusal is the expected outcome of most inputs
    }
}

}  // namespace strata::fuzz

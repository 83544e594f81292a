// Fuzz entry: `--set` lines applied to a built-in preset, then the effective config written.
#include <algorithm>
#include <string>
#include <vector>

#include "src/common/error.h"
#include "src/params/preset_io.h"
#include "tests/fuzz/fuzz_entries.h"
#include "tests/fuzz/fuzz_input.h"

namespace strata::fuzz {

void FuzzOverride(std::string_view data) {
    FuzzInput input(data);
    static const std::vector<SceneConfig> presets = [] {
        std::vector<SceneConfig> configs;
        for (const std::string& name : BuiltinPresetNames())
            configs.push_back(ParsePreset(BuiltinPresetText(name), name));
        return configs;
    }();
    SceneConfig config = presets[input.Byte() % presets.size()];
    std::string_view lines = input.Rest();
    while (!lines.empty()) {
        const size_t end = std::min(lines.find('\n'), lines.size());
        try {
            ApplyOverride(config, std::string(lines.substr(0, end)));
        } catch (const Error&) {
            // a refused override leaves the config as it was; the next line still applies
        }
        lines.remove_prefix(std::min(end + 1, lines.size()));
    }
    // Written, not parsed back: parsing a whole effective config would take 9 in 10 of the
    // target's time; the preset target parses back what it writes.
    WriteEffectiveConfig(config);
}

}  // namespace strata::fuzz

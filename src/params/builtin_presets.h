// The presets/*.toml files embedded into strata_params (builtin_presets.cpp is generated).
#pragma once

#include <span>
#include <string_view>

namespace strata {

/// One embedded preset file.
struct EmbeddedPreset {
    std::string_view name;  ///< file name without .toml
    std::string_view text;  ///< the file's TOML text
};

/// The embedded presets, sorted by name.
std::span<const EmbeddedPreset> EmbeddedPresets();

}  // namespace strata

// Presets: TOML scene files (built in or on disk) read into a SceneConfig, `--set` overrides,
// and the effective configuration written next to every output.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "src/scene/scene_config.h"

namespace strata {

/// Reads a built-in preset by name, or a .toml file (a path: contains '/' or ends in .toml, or
/// names an existing file). Unknown name: UsageError listing the built-ins and the nearest one.
/// An unreadable file or a TOML syntax error: Error naming the file and line. An unknown key, a
/// wrong type or a bad layer geometry: UsageError naming the key, file and line (and the
/// nearest valid key).
///
/// A preset may start from another: `base = "coastal-arch"` (a built-in name, or a path, taken
/// relative to the preset's own folder) gives every key the base's value, then the preset's
/// own keys override it; its `[[layers]]`, when given, replace the base's column whole (a
/// column of beds is one thing: merging two by index would silently mix them). A bad base
/// names this file and line.
SceneConfig LoadPreset(const std::string& nameOrPath);

/// Parses preset text; `source` names it in error messages ("presets/canyon.toml"). A `base`
/// here may name a built-in or a path relative to the working directory.
SceneConfig ParsePreset(std::string_view text, const std::string& source);

/// Applies one `--set KEY=VALUE`: any scene key ("water.level=3.5"), or a layer key by index
/// ("layers[1].activation_energy=0.3") or by name ("layers.sandstone.activation_energy=0.3").
/// An unknown key, a bad value or a layer index out of range throws UsageError; an unknown key
/// names the nearest valid one: "unknown preset key 'water.levle' (did you mean 'water.level'?)".
void ApplyOverride(SceneConfig& config, const std::string& keyEqualsValue);

/// The configuration as commented TOML: every key with its value and a unit/meaning comment.
/// ParsePreset of this text gives back an identical SceneConfig.
std::string WriteEffectiveConfig(const SceneConfig& config);

/// Names of the built-in presets (the presets/*.toml files embedded at build time), sorted.
std::vector<std::string> BuiltinPresetNames();
/// The TOML text of a built-in preset; UsageError for an unknown name.
std::string BuiltinPresetText(const std::string& name);

}  // namespace strata

// The embedded validation scene files, parsed like presets.
#include "src/validation/validation_scenes.h"

#include <span>

#include "src/common/error.h"
#include "src/params/builtin_presets.h"
#include "src/params/preset_io.h"

namespace strata {

/// Generated from src/validation/scenes/*.toml by src/params/embed_presets.cmake.
std::span<const EmbeddedPreset> EmbeddedValidationScenes();

SceneConfig LoadValidationScene(const std::string& name) {
    for (const EmbeddedPreset& s : EmbeddedValidationScenes())
        if (s.name == name) return ParsePreset(s.text, "src/validation/scenes/" + name + ".toml");
    std::string known;
    for (const std::string& n : ValidationSceneNames()) known += (known.empty() ? "" : ", ") + n;
    throw UsageError(name, "no validation scene file of that name (known: " + known + ")");
}

std::vector<std::string> ValidationSceneNames() {
    std::vector<std::string> names;
    for (const EmbeddedPreset& s : EmbeddedValidationScenes()) names.emplace_back(s.name);
    return names;
}

}  // namespace strata

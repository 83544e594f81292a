// The validation scenes that a scene file can describe (src/validation/scenes/*.toml, embedded
// at build time): read through the presets' parser, so a hard case's water, forces, beds and
// settings are written the way a user writes a preset; the checks, and what a file cannot say
// (a heightfield with holes, a resolution in particles across a feature), stay in C++.
#pragma once

#include <string>
#include <vector>

#include "src/scene/scene_config.h"

namespace strata {

/// The scene file `name` (e.g. "hard-utm") parsed; UsageError naming the known ones if none.
SceneConfig LoadValidationScene(const std::string& name);

/// The names of the embedded scene files, sorted.
std::vector<std::string> ValidationSceneNames();

}  // namespace strata

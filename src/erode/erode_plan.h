// The plan stage of `strata erode` (and `strata info`): the spacing, counts, memory and run
// time of the scene, decided from the heightfield alone before anything is allocated.
#pragma once

#include <string>
#include <vector>

#include "cuda/platform.h"
#include "src/scene/scene_config.h"
#include "src/scene/scene_plan.h"
#include "src/terrain/heightfield.h"

namespace strata {

/// A built-in preset's spacing is made for its own terrain: on an input heightfield the run
/// chooses the spacing (`sim.spacing = "auto"`) unless --set sim.spacing or a preset file gives
/// one. Applies that rule to `config`.
void UseAutoSpacingOnInput(SceneConfig& config, const std::string& preset,
                           const std::vector<std::string>& overrides, bool hasInput);

struct ErodePlan {
    PlanLimits limits;
    SpacingChoice choice;
    std::string Text() const;  ///< what was chosen and why, counts, memory, expected time
};

/// Plans the scene and fixes `config.sim.spacing` (and the rock spacing) to the choice. Throws
/// strata::Error with the figures and the spacing that would fit when the scene cannot run
/// within the memory: `maxMemory` bytes of host memory (0: what the machine has available).
ErodePlan PlanErode(SceneConfig& config, const Heightfield& terrain, Backend backend,
                    size_t maxMemory = 0);

}  // namespace strata

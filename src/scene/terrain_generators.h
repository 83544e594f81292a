// Built-in terrains for presets that need no input file (headland, sea stacks, mesa, ...).
#pragma once

#include "src/scene/scene_config.h"
#include "src/terrain/heightfield.h"

namespace strata {

/// Generates the preset's terrain as a local Heightfield (no georeferencing). Throws
/// strata::UsageError naming `terrain.generator` for an unknown kind.
Heightfield GenerateTerrain(const TerrainGenerator& g, uint32_t seed);

/// The generator kinds GenerateTerrain knows.
const char* const* TerrainGeneratorKinds();

}  // namespace strata

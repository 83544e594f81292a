// Fixed inputs of the render tests: synthetic layered mesa, the Kagwene DEM crop, an arch.
#pragma once

#include <openvdb/openvdb.h>

#include "render/color_volume.h"
#include "src/terrain/heightfield.h"

namespace strata::render::testing {

/// A 96x72-cell (10 m) plain with a two-step layered mesa and a terraced ridge. `retreat`
/// moves the cliffs back by that many metres and cuts a gully (the "after" terrain).
Heightfield MesaTerrain(double retreat = 0.0);

/// Sandstone-coloured strata `thickness` metres thick, dipping gently to the west.
ColorFn StrataColors(double thickness = 12.0);

/// tests/render/data/kagwene_64.r32: 64x64 float32 heights, 30.70955 m cells, -9999 = nodata.
Heightfield KagweneTerrain();

/// A flat 31x21-cell (4 m) ground at z = 1 under the arch.
Heightfield ArchGround();

/// A 60 x 16 x 36 m box with a sphere (r = 24 m) cut out of its base: a free-standing arch
/// centred at (60, 40) in ArchGround's frame. 0.5 m voxels.
openvdb::FloatGrid::Ptr ArchLevelSet();

}  // namespace strata::render::testing

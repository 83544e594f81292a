// Scene drawing with fixed-function OpenGL: sun lighting (ambient + diffuse), colour, water.
#pragma once

#include <optional>
#include <vector>

#include "render/camera.h"
#include "render/color_volume.h"
#include "render/mesh.h"

namespace strata::render {

/// A directional sun. Lit colour = base * (ambient + diffuse * max(0, n.sun)), clamped to 1.
struct Lighting {
    double sunAzimuthDeg = 315.0;  ///< compass direction towards the sun (315 = north-west)
    double sunElevationDeg = 45.0;
    float ambient = 0.35f;
    float diffuse = 0.75f;
};

/// An optional semi-transparent water body filling the scene's x-y extent up to `level`
/// (a surface plus side walls, like a glass tank around a terrain block).
struct Water {
    double level = 0.0;  ///< z of the surface in metres (before vertical exaggeration)
    Color3 color{0.10f, 0.33f, 0.62f};
    float opacity = 0.55f;
    /// The box's sides down to the floor too (a sea, which reaches the domain's edges); false:
    /// the surface only (a lake, held inside the terrain).
    bool sides = true;
};

/// One mesh and how to colour it: `volume` (per-pixel 3-D texture) if set, else the mesh's
/// per-vertex colours if it has them, else `flatColor`.
struct DrawItem {
    const Mesh* mesh = nullptr;
    const ColorVolume* volume = nullptr;
    Color3 flatColor{0.8f, 0.8f, 0.8f};
};

/// Everything about a frame that is not geometry.
struct SceneStyle {
    Lighting lighting;
    std::optional<Water> water;
    Color3 background{0.93f, 0.94f, 0.96f};
};

/// Clears the current GL context's buffers and draws `items` (and the water plane over the
/// x-y extent of `sceneBounds`). Throws strata::Error on a GL error.
void DrawScene(const std::vector<DrawItem>& items, const ViewMatrices& view,
               const SceneStyle& style, const Bounds& sceneBounds);

}  // namespace strata::render

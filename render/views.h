// The views: orbit perspective, top-down hillshade, erosion-depth map, before/after pair.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/camera.h"
#include "render/color_volume.h"
#include "render/colormap.h"
#include "render/draw.h"
#include "render/image.h"
#include "render/mesh.h"
#include "src/terrain/heightfield.h"

namespace strata::render {

/// Settings shared by the orbit, hillshade and before/after views.
struct RenderOptions {
    int width = 800;  ///< output pixels (the whole picture, both panels for before/after)
    int height = 600;
    OrbitCamera camera;  ///< ignored by the hillshade
    Lighting lighting;
    std::optional<Water> water;
    double verticalExaggeration = 1.0;
    bool skirt = true;  ///< orbit views of heightfields: walls from the edges down to a base
    Color3 background{0.93f, 0.94f, 0.96f};
    int supersample = 2;  ///< renders at N x N the size and box-filters down (anti-aliasing)
    ColorVolumeResolution colorResolution;
};

/// A mesh and its colouring. An empty `color` gives the elevation ramp over the scene's z range.
struct SceneObject {
    const Mesh* mesh = nullptr;
    ColorFn color;
};

/// Perspective orbit view of several meshes (e.g. a terrain and a VDB solid, or
/// MeshFromLevelSet(grid) alone). The camera frames `frame` if given (keep one frame fixed
/// across a time lapse), else the union of the mesh bounds. Throws strata::Error.
Image RenderMeshes(const std::vector<SceneObject>& objects, const RenderOptions& options,
                   const Bounds* frame = nullptr);

/// Perspective orbit view of a heightfield coloured by `color` (strata), or by elevation.
Image RenderHeightfield(const Heightfield& terrain, const RenderOptions& options,
                        const ColorFn& color = {});

/// The mesh the orbit views draw for `terrain`: MeshFromHeightfield plus, if options.skirt,
/// walls down to `skirtBase` (default: SkirtBase of the terrain's height range).
Mesh TerrainMesh(const Heightfield& terrain, const RenderOptions& options,
                 std::optional<float> skirtBase = std::nullopt);

/// Top-down orthographic shaded relief, north up: white lit by the sun of `options.lighting`
/// (Lambert, ambient 0.12, its ambient/diffuse are not used), or tinted by `color`.
Image RenderHillshade(const Heightfield& terrain, const RenderOptions& options,
                      const ColorFn& color = {});

/// Settings of the erosion-depth map.
struct DepthMapOptions {
    int width = 800;  ///< whole picture: map plus scale bar
    int height = 600;
    Colormap colormap = Colormap::kViridis;
    std::optional<std::pair<double, double>> range;  ///< colour range; default [min(0,lo), hi]
    std::string title = "DEPTH (M)";
    /// Share of sun shading mixed in for relief (0 = pure colormap). Flat ground keeps the
    /// exact colormap colour; slopes facing away from the sun get darker.
    float reliefShading = 0.35f;
    double sunAzimuthDeg = 315.0;
    double sunElevationDeg = 45.0;
    double verticalExaggeration = 1.0;
    Color3 background{1.0f, 1.0f, 1.0f};
    int supersample = 2;
};

/// Top-down map of `depth` (one value per cell, metres of material removed; NaN = unknown,
/// grey) over the terrain, with a colour-scale bar and tick labels on the right. Invalid
/// cells are left as background. Throws strata::Error if depth.size() != CellCount().
Image RenderDepthMap(const Heightfield& terrain, const std::vector<float>& depth,
                     const DepthMapOptions& options = {});

/// `before` and `after` side by side (each options.width/2 wide) from the same camera,
/// framing and colour range, labelled BEFORE and AFTER.
Image RenderBeforeAfter(const Heightfield& before, const Heightfield& after,
                        const RenderOptions& options, const ColorFn& color = {});

/// Places two images of equal height side by side with a thin seam and corner labels.
Image SideBySide(const Image& left, const Image& right, const std::string& leftLabel = "",
                 const std::string& rightLabel = "");

}  // namespace strata::render

// The views: build meshes and colour volumes, set up a camera, draw off-screen, compose panels.
#include "render/views.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "render/font.h"
#include "render/heightfield_mesh.h"
#include "render/osmesa_context.h"
#include "render/scale_bar.h"
#include "src/common/error.h"

namespace strata::render {
namespace {

enum class Projection { kOrbit, kTopDown };

// Hillshades are nearly pure Lambert shading (as gdaldem's), with a little ambient so that
// slopes facing away from the sun keep some detail.
constexpr float kHillshadeAmbient = 0.12f;

void CheckSize(int width, int height) {
    if (width < 1 || height < 1) {
        throw Error("render", "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                  " must be positive");
    }
}

// Draws one frame off-screen at supersample x the size and filters it down.
Image DrawFrame(const std::vector<DrawItem>& items, const Bounds& frame, const SceneStyle& style,
                Projection projection, const OrbitCamera& camera, double exaggeration, int width,
                int height, int supersample) {
    CheckSize(width, height);
    const int ss = std::clamp(supersample, 1, 4);
    OsmesaContext context(width * ss, height * ss);
    glViewport(0, 0, width * ss, height * ss);
    const double aspect = double(width) / double(height);
    const ViewMatrices view = projection == Projection::kOrbit
                                  ? OrbitView(camera, frame, aspect, exaggeration)
                                  : TopDownView(frame, aspect, exaggeration);
    DrawScene(items, view, style, frame);
    return Downsample(context.ReadImage(), ss);
}

SceneStyle StyleOf(const RenderOptions& options) {
    return {options.lighting, options.water, options.background};
}

// Renders `objects` with colour volumes sampled per mesh (default colour: the ramp over
// the z range of `frame`).
Image RenderObjects(const std::vector<SceneObject>& objects, const Bounds& frame,
                    const RenderOptions& options, Projection projection,
                    std::optional<Color3> flatDefault = std::nullopt) {
    if (frame.Empty()) throw Error("render", "nothing to render (no valid triangles)");
    std::vector<std::unique_ptr<ColorVolume>> volumes;
    std::vector<DrawItem> items;
    const ColorFn ramp = ElevationColor(frame.min[2], frame.max[2]);
    for (const SceneObject& object : objects) {
        if (object.mesh == nullptr || object.mesh->Empty()) continue;
        DrawItem item{object.mesh, nullptr, flatDefault.value_or(Color3{0.8f, 0.8f, 0.8f})};
        if (object.color || !flatDefault) {
            volumes.push_back(std::make_unique<ColorVolume>(
                SampleColorVolume(object.color ? object.color : ramp, object.mesh->ComputeBounds(),
                                  options.colorResolution)));
            item.volume = volumes.back().get();
        }
        items.push_back(item);
    }
    return DrawFrame(items, frame, StyleOf(options), projection, options.camera,
                     options.verticalExaggeration, options.width, options.height,
                     options.supersample);
}

Bounds UnionBounds(const std::vector<SceneObject>& objects) {
    Bounds bounds;
    for (const SceneObject& object : objects) {
        if (object.mesh != nullptr) bounds.Extend(object.mesh->ComputeBounds());
    }
    return bounds;
}

}  // namespace

Image RenderMeshes(const std::vector<SceneObject>& objects, const RenderOptions& options,
                   const Bounds* frame) {
    return RenderObjects(objects, frame != nullptr ? *frame : UnionBounds(objects), options,
                         Projection::kOrbit);
}

Mesh TerrainMesh(const Heightfield& terrain, const RenderOptions& options,
                 std::optional<float> skirtBase) {
    Mesh mesh = MeshFromHeightfield(terrain);
    if (options.skirt && !mesh.Empty()) {
        const auto [lo, hi] = HeightRange(terrain);
        AddSkirt(mesh, skirtBase.value_or(SkirtBase(lo, hi)));
    }
    return mesh;
}

Image RenderHeightfield(const Heightfield& terrain, const RenderOptions& options,
                        const ColorFn& color) {
    const Mesh mesh = TerrainMesh(terrain, options);
    const auto [lo, hi] = HeightRange(terrain);  // the ramp spans the surface, not the skirt
    return RenderMeshes({{&mesh, color ? color : ElevationColor(lo, hi)}}, options);
}

Image RenderHillshade(const Heightfield& terrain, const RenderOptions& options,
                      const ColorFn& color) {
    const Mesh mesh = MeshFromHeightfield(terrain);
    RenderOptions shaded = options;
    shaded.lighting.ambient = kHillshadeAmbient;
    shaded.lighting.diffuse = 1.0f - kHillshadeAmbient;
    return RenderObjects({{&mesh, color}}, mesh.ComputeBounds(), shaded, Projection::kTopDown,
                         Color3{1.0f, 1.0f, 1.0f});
}

Image RenderDepthMap(const Heightfield& terrain, const std::vector<float>& depth,
                     const DepthMapOptions& options) {
    CheckSize(options.width, options.height);
    if (depth.size() != terrain.CellCount()) {
        throw Error("render", "depth map has " + std::to_string(depth.size()) + " values for " +
                                  std::to_string(terrain.CellCount()) + " cells");
    }
    std::vector<size_t> cells;
    Mesh mesh = MeshFromHeightfield(terrain, &cells);
    double lo = 0.0, hi = 0.0;
    if (options.range) {
        std::tie(lo, hi) = *options.range;
    } else {
        bool any = false;
        for (size_t cell : cells) {
            if (!std::isfinite(depth[cell])) continue;
            lo = any ? std::min(lo, double(depth[cell])) : depth[cell];
            hi = any ? std::max(hi, double(depth[cell])) : depth[cell];
            any = true;
        }
        lo = std::min(lo, 0.0);
    }
    if (!(hi > lo)) hi = lo + 1.0;
    mesh.colors.resize(mesh.positions.size());
    for (size_t v = 0; v < cells.size(); ++v) {
        const float d = depth[cells[v]];
        mesh.colors[v] = std::isfinite(d) ? MapColor(options.colormap, (d - lo) / (hi - lo))
                                          : Color3{0.55f, 0.55f, 0.55f};
    }
    const int textScale = std::max(1, options.height / 240);
    const int barWidth = ScaleBarWidth(lo, hi, options.title, textScale);
    const int mapWidth = options.width - barWidth;
    if (mapWidth < 16) throw Error("render", "image too narrow for a depth map with its scale bar");

    SceneStyle style;
    const float shade = std::clamp(options.reliefShading, 0.0f, 1.0f);
    const double sinSun =
        std::sin(std::clamp(options.sunElevationDeg, 0.0, 90.0) * std::numbers::pi / 180.0);
    style.lighting = {options.sunAzimuthDeg, options.sunElevationDeg, float(1.0 - shade * sinSun),
                      shade};  // flat ground: exactly 1
    style.background = options.background;
    const Image map =
        DrawFrame({{&mesh, nullptr, {}}}, mesh.ComputeBounds(), style, Projection::kTopDown, {},
                  options.verticalExaggeration, mapWidth, options.height, options.supersample);
    Image out(options.width, options.height, ToRgba8(options.background));
    Blit(map, out, 0, 0);
    DrawScaleBar(out, mapWidth, 0, barWidth, options.height, options.colormap, lo, hi,
                 options.title, textScale);
    return out;
}

Image RenderBeforeAfter(const Heightfield& before, const Heightfield& after,
                        const RenderOptions& options, const ColorFn& color) {
    CheckSize(options.width, options.height);
    if (options.width < 2) throw Error("render", "before/after needs an image at least 2 wide");
    const auto [lo0, hi0] = HeightRange(before);
    const auto [lo1, hi1] = HeightRange(after);
    const float lo = std::min(lo0, lo1), hi = std::max(hi0, hi1);
    const Mesh meshBefore = TerrainMesh(before, options, SkirtBase(lo, hi));
    const Mesh meshAfter = TerrainMesh(after, options, SkirtBase(lo, hi));
    Bounds frame = meshBefore.ComputeBounds();
    frame.Extend(meshAfter.ComputeBounds());
    // One frame and one default colour range for both, so only the terrain differs.
    const ColorFn shared = color ? color : ElevationColor(lo, hi);
    RenderOptions left = options;
    left.width = options.width / 2;
    RenderOptions right = options;
    right.width = options.width - left.width;
    const Image a = RenderMeshes({{&meshBefore, shared}}, left, &frame);
    const Image b = RenderMeshes({{&meshAfter, shared}}, right, &frame);
    return SideBySide(a, b, "BEFORE", "AFTER");
}

Image SideBySide(const Image& left, const Image& right, const std::string& leftLabel,
                 const std::string& rightLabel) {
    if (left.height != right.height) throw Error("render", "side-by-side images differ in height");
    Image out(left.width + right.width, left.height);
    Blit(left, out, 0, 0);
    Blit(right, out, left.width, 0);
    const int s = std::max(1, out.height / 240);
    FillRect(out, left.width - s, 0, 2 * s, out.height, {60, 60, 60, 255});
    const Rgba8 ink{20, 20, 20, 255};
    DrawText(out, 4 * s, 4 * s, leftLabel, ink, s);
    DrawText(out, left.width + 4 * s, 4 * s, rightLabel, ink, s);
    return out;
}

}  // namespace strata::render

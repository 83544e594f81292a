// Renders of an erode run: strata-coloured orbit views, hillshade, depth map, the solid mesh.
#include "src/erode/erode_renders.h"

#include <filesystem>

#include "render/png_io.h"
#include "render/vdb_mesh.h"
#include "render/views.h"

namespace strata {

std::optional<render::Water> StillWaterDrawn(const SceneConfig& config) {
    if (config.water.fill == "river") return std::nullopt;
    render::Water w{config.water.level - config.input.heightOffset};
    w.sides = config.water.fill != "lake";
    return w;
}

void WriteErodeRenders(const std::string& dir, const ErodeRenderInputs& in,
                       std::vector<std::string>& written) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    auto out = [&](const char* name) { return (fs::path(dir) / name).string(); };
    render::RenderOptions view;
    view.width = 960;
    view.height = 720;
    view.camera.azimuthDeg = 210.0;
    view.camera.elevationDeg = 30.0;
    view.water = in.water;

    const std::string after = out("after.png");
    render::WritePng(after, render::RenderHeightfield(*in.after, view, in.strataColour));
    written.push_back(after);

    render::RenderOptions pair = view;
    pair.width = 1600;
    pair.height = 600;
    const std::string beforeAfter = out("before_after.png");
    render::WritePng(beforeAfter,
                     render::RenderBeforeAfter(*in.before, *in.after, pair, in.strataColour));
    written.push_back(beforeAfter);

    const std::string hillshade = out("hillshade.png");
    render::WritePng(hillshade, render::RenderHillshade(*in.after, view, in.strataColour));
    written.push_back(hillshade);

    render::DepthMapOptions depth;
    depth.title = "ROCK DISSOLVED (M)";
    const std::string depthPath = out("dissolved.png");
    render::WritePng(depthPath, render::RenderDepthMap(*in.after, in.dissolvedThickness, depth));
    written.push_back(depthPath);

    if (in.solid) {
        const render::Mesh solid = render::MeshFromLevelSet(in.solid);
        render::RenderOptions s = view;
        s.water.reset();
        const std::string solidPath = out("solid.png");
        render::WritePng(solidPath, render::RenderMeshes({{&solid, in.strataColour}}, s));
        written.push_back(solidPath);
    }
}

}  // namespace strata

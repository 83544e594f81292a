// `strata render IN OUT.png`: off-screen PNG renders (orbit, hillshade, depth, before/after).
#include <algorithm>
#include <cctype>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "render/color_volume.h"
#include "render/heightfield_mesh.h"
#include "render/png_io.h"
#include "render/vdb_mesh.h"
#include "render/views.h"
#include "src/cli/full_commands.h"
#include "src/cli/option_checks.h"
#include "src/common/error.h"
#include "src/terrain/gdal_heightfield.h"

namespace strata::cli {
namespace {

struct RenderCommandOptions {
    std::string input, output, view = "orbit", size = "800x600", vdb, grid = "solid", after;
    std::string rawSize;
    double rawCellSize = 1.0;
    double azimuth = 210.0, elevation = 35.0, distance = 0.0, fov = 35.0;
    double sunAzimuth = 315.0, sunElevation = 45.0, waterLevel = 0.0, exaggeration = 1.0;
    bool hasWater = false;
};

/// "WxH" -> {W, H}; UsageError naming `option` otherwise.
std::pair<int, int> ParseSize(const std::string& text, const std::string& option) {
    const size_t x = text.find_first_of("xX");
    const auto isNumber = [](const std::string& s) {
        return !s.empty() && s.size() <= 5 &&
               std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
    };
    if (x == std::string::npos || !isNumber(text.substr(0, x)) || !isNumber(text.substr(x + 1))) {
        throw UsageError(option, "expected WIDTHxHEIGHT (e.g. 800x600), got \"" + text + "\"");
    }
    const int w = std::stoi(text.substr(0, x)), h = std::stoi(text.substr(x + 1));
    if (w < 1 || h < 1 || w > 16384 || h > 16384) {
        throw UsageError(option, "width and height must be 1..16384, got \"" + text + "\"");
    }
    return {w, h};
}

bool IsVdbPath(const std::string& path) {
    if (path.size() < 4) return false;
    std::string ext = path.substr(path.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".vdb";
}

Heightfield LoadHeightfield(const std::string& path, const RenderCommandOptions& o) {
    HeightfieldReadOptions read;
    if (!o.rawSize.empty()) {
        std::tie(read.rawWidth, read.rawHeight) = ParseSize(o.rawSize, "--raw-size");
        read.rawCellSize = o.rawCellSize;
    }
    return ReadHeightfield(path, read);
}

/// What the options' own checks (CLI11 validators) cannot see: combinations of options.
void CheckOptionCombinations(const RenderCommandOptions& o) {
    if ((o.view == "depth" || o.view == "before-after") && o.after.empty()) {
        throw UsageError("--after", "the " + o.view + " view needs --after FILE");
    }
    if (!o.vdb.empty() && o.view != "orbit") {
        throw UsageError("--vdb", "only the orbit view draws VDB solids");
    }
    if (IsVdbPath(o.input) && o.view != "orbit") {
        throw UsageError(o.input, "a .vdb input can only be drawn with --view orbit");
    }
}

// Material removed per cell (before - after), NaN where either is invalid.
std::vector<float> DepthBetween(const Heightfield& before, const Heightfield& after) {
    if (before.width != after.width || before.height != after.height) {
        throw Error(after.sourcePath, "is " + std::to_string(after.width) + "x" +
                                          std::to_string(after.height) + ", the input is " +
                                          std::to_string(before.width) + "x" +
                                          std::to_string(before.height));
    }
    std::vector<float> depth(before.CellCount(), std::numeric_limits<float>::quiet_NaN());
    for (size_t i = 0; i < depth.size(); ++i) {
        if (before.valid[i] && after.valid[i]) depth[i] = before.z[i] - after.z[i];
    }
    return depth;
}

render::Image Render(const RenderCommandOptions& o) {
    const auto [width, height] = ParseSize(o.size, "--size");
    render::RenderOptions ro;
    ro.width = width;
    ro.height = height;
    ro.camera = {o.azimuth, o.elevation, o.distance, o.fov};
    ro.lighting.sunAzimuthDeg = o.sunAzimuth;
    ro.lighting.sunElevationDeg = o.sunElevation;
    ro.verticalExaggeration = o.exaggeration;
    if (o.hasWater) ro.water = render::Water{o.waterLevel};

    if (IsVdbPath(o.input)) {
        const render::Mesh solid = render::MeshFromVdbFile(o.input, o.grid);
        return render::RenderMeshes({{&solid, {}}}, ro);
    }
    const Heightfield terrain = LoadHeightfield(o.input, o);
    if (o.view == "hillshade") return render::RenderHillshade(terrain, ro);
    if (o.view == "depth") {
        const Heightfield after = LoadHeightfield(o.after, o);
        render::DepthMapOptions dm;
        dm.width = width;
        dm.height = height;
        dm.sunAzimuthDeg = o.sunAzimuth;
        dm.sunElevationDeg = o.sunElevation;
        dm.verticalExaggeration = o.exaggeration;
        return render::RenderDepthMap(terrain, DepthBetween(terrain, after), dm);
    }
    if (o.view == "before-after") {
        return render::RenderBeforeAfter(terrain, LoadHeightfield(o.after, o), ro);
    }
    if (o.vdb.empty()) return render::RenderHeightfield(terrain, ro);
    // Terrain and solid in one scene (the solid must be in the terrain's local frame).
    const render::Mesh ground = render::TerrainMesh(terrain, ro);
    const render::Mesh solid = render::MeshFromVdbFile(o.vdb, o.grid);
    const auto [lo, hi] = render::HeightRange(terrain);
    const render::ColorFn ramp = render::ElevationColor(lo, hi);
    return render::RenderMeshes({{&ground, ramp}, {&solid, ramp}}, ro);
}

}  // namespace

void AddRenderCommand(CLI::App& app, GlobalOptions& global) {
    auto opts = std::make_shared<RenderCommandOptions>();
    CLI::App* sub = app.add_subcommand("render", "Render a heightfield or VDB solid to a PNG");
    sub->add_option("IN", opts->input, "Heightfield raster (any GDAL format, .r16/.r32) or .vdb")
        ->required();
    sub->add_option("OUT", opts->output, "PNG file to write (atomically)")->required();
    sub->add_option("--view", opts->view, "What to draw")
        ->check(CLI::IsMember({"orbit", "hillshade", "depth", "before-after"}))
        ->capture_default_str();
    sub->add_option("--size", opts->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    sub->add_option("--azimuth", opts->azimuth,
                    "Camera compass direction from the target, degrees (180 = from the south)")
        ->capture_default_str();
    sub->add_option("--elevation", opts->elevation, "Camera elevation, degrees")
        ->check(CLI::Range(-90.0, 90.0))
        ->check(kNotNan)
        ->capture_default_str();
    sub->add_option("--distance", opts->distance, "Camera distance, metres (0 = fit the view)")
        ->check(kNonNegative)
        ->capture_default_str();
    sub->add_option("--fov", opts->fov, "Vertical field of view, degrees")
        ->check(CLI::Range(1.0, 170.0))
        ->check(kNotNan)
        ->capture_default_str();
    sub->add_option("--sun-azimuth", opts->sunAzimuth, "Compass direction towards the sun")
        ->capture_default_str();
    sub->add_option("--sun-elevation", opts->sunElevation, "Sun elevation, degrees")
        ->check(CLI::Range(0.0, 90.0))
        ->check(kNotNan)
        ->capture_default_str();
    CLI::Option* water =
        sub->add_option("--water-level", opts->waterLevel, "Draw a water surface at this z (m)");
    sub->add_option("--exaggeration", opts->exaggeration, "Vertical exaggeration")
        ->check(kPositive)
        ->capture_default_str();
    sub->add_option("--vdb", opts->vdb, "Also draw the solid of this .vdb (orbit view)");
    sub->add_option("--grid", opts->grid, "Grid name in .vdb files")->capture_default_str();
    sub->add_option("--after", opts->after,
                    "Eroded heightfield for --view depth (IN - AFTER) and before-after");
    sub->add_option("--raw-size", opts->rawSize, "WIDTHxHEIGHT of .r16/.r32 raw inputs");
    sub->add_option("--cell-size", opts->rawCellSize, "Metres per cell of raw inputs")
        ->check(kPositive)
        ->capture_default_str();
    sub->callback([opts, water, &global] {
        opts->hasWater = water->count() > 0;
        CheckOptionCombinations(*opts);
        const render::Image image = Render(*opts);
        render::WritePng(opts->output, image);
        if (!global.quiet) {
            std::cout << "strata render: wrote " << opts->output << " (" << image.width << "x"
                      << image.height << ", " << (IsVdbPath(opts->input) ? "vdb " : "")
                      << opts->view << ")\n";
        }
    });
}

}  // namespace strata::cli

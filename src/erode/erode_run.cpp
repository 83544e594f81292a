// The erode job: preset -> terrain -> particles -> simulation -> eroded heightmap, masks, solid.
#include "src/erode/erode_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "src/common/atomic_file.h"
#include "src/common/error.h"
#include "src/erode/erode_plan.h"
#include "src/params/preset_io.h"
#include "src/scene/scene_builder.h"
#include "src/scene/terrain_generators.h"
#include "src/terrain/raw_heightfield.h"
#if !defined(STRATA_CORE_ONLY)
#include "render/frame_writer.h"
#include "src/erode/erode_renders.h"
#include "src/export/vdb_solid.h"
#include "src/terrain/gdal_heightfield.h"
#endif

namespace strata {

namespace fs = std::filesystem;

namespace {

Heightfield LoadTerrain(const ErodeOptions& o, const SceneConfig& config) {
    if (o.input.empty()) {
        if (config.terrain.kind.empty())
            throw UsageError("terrain.generator",
                             "preset '" + config.name +
                                 "' has no built-in terrain: give an "
                                 "input heightfield (strata erode IN OUT --preset " +
                                 config.name + ")");
        return GenerateTerrain(config.terrain, config.seed);
    }
#if defined(STRATA_CORE_ONLY)
    throw UsageError(o.input,
                     "this strata was built without GDAL (STRATA_CORE_ONLY): only the "
                     "built-in terrains of the presets can be read");
#else
    HeightfieldReadOptions r;
    r.band = config.input.band;
    r.srcWin = o.srcWin;
    r.projWin = o.projWin;
    if (config.input.verticalMax > config.input.verticalMin)
        r.verticalRange = std::make_pair(config.input.verticalMin, config.input.verticalMax);
    return ReadHeightfield(o.input, r);
#endif
}

#if defined(STRATA_CORE_ONLY)
/// A heightfield holding one mask on the input's grid, for writers that take heightfields.
Heightfield MaskField(const Heightfield& like, std::vector<float> values) {
    Heightfield m = like;
    m.z = std::move(values);
    return m;
}
#endif

void WriteMask(const Heightfield& like, const std::vector<float>& values, const std::string& path,
               std::vector<std::string>& written) {
#if defined(STRATA_CORE_ONLY)
    WriteRawHeightfield(MaskField(like, values), path);
#else
    WriteFloatMask(like, values, path);
#endif
    written.push_back(path);
}

std::string MaskExtension() {
#if defined(STRATA_CORE_ONLY)
    return ".r32";
#else
    return ".tif";
#endif
}

/// Fails in the first second what would fail after the simulation: a missing output folder,
/// an unknown format or creation option.
void CheckOutputs(const ErodeOptions& o, const fs::path& outDir, const std::string& heightmap) {
    if (!o.input.empty() && !outDir.empty() && !fs::is_directory(outDir))
        throw Error(o.output, "the output folder " + outDir.string() + " does not exist");
    if (o.input.empty() && fs::exists(outDir) && !fs::is_directory(outDir))
        throw Error(o.output,
                    "exists and is not a folder (without an input, OUT is the output "
                    "folder)");
#if defined(STRATA_CORE_ONLY)
    (void)heightmap;
#else
    HeightfieldWriteOptions w;
    w.format = o.format;
    w.creationOptions = o.creationOptions;
    CheckHeightfieldOutput(heightmap, w);
#endif
}

std::string SafeName(std::string s) {
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

}  // namespace

std::string ErodeSummary::Text() const {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(3);
    s << "strata erode: preset " << config.name << " on " << device << "\n";
    s << "particles: " << counts.fluid << " fluid, " << counts.solute << " rock (erodible), "
      << counts.shell << " rock shell, " << counts.boundary << " walls; "
      << double(counts.bytes) / (1 << 20) << " MiB\n";
    s << plan.choice.why << "\n";
    s << "simulated " << steps.time << " s in " << steps.steps << " steps (dt " << steps.dtMin
      << ".." << steps.dtMax << " s), wall " << wallSeconds << " s, solver " << config.sim.solver;
    if (steps.densityIterations > 0)
        s << " (" << double(steps.densityIterations) / double(std::max(steps.steps, 1L))
          << " density iterations per step, " << steps.unconvergedSolves << " unconverged)";
    s << "\n";
    // WCSPH's density error grows as Mach^2: at c0 = 10 vmax it stays near 1 %.
    const double mach = steps.maxSpeed / (10.0 * std::max(config.sim.maxSpeed, 0.1));
    s << "fastest water " << steps.maxSpeed << " m/s = Mach " << mach << " (sound speed 10 x "
      << "sim.max_speed)";
    if (mach > 0.1) s << ": above 0.1, compression exceeds ~1 %; raise sim.max_speed";
    s << "\n";
    if (steps.clampedAtDomain > 0)
        s << "water held at the domain's faces: " << steps.clampedAtDomain
          << " particle-steps (it would have left the simulated box; none was lost)\n";
    s << "dissolved particles: " << eroded.dissolvedParticles << "\n";
    s << "layer                  sampled_m3  dissolved_m3  fraction\n";
    for (const LayerTally& t : eroded.layers) {
        s << "  " << t.name;
        for (size_t k = t.name.size(); k < 20; ++k) s << ' ';
        s << "  " << t.sampledVolume << "  " << t.dissolvedVolume << "  "
          << (t.sampledVolume > 0 ? t.dissolvedVolume / t.sampledVolume : 0.0) << "\n";
    }
    s << "arch: " << (arch.found ? "FOUND" : "none") << " (" << arch.summary << ")\n";
    s << "detached rock: " << detached.Summary() << "\n";
    for (const std::string& w : written) s << "wrote " << w << "\n";
    return s.str();
}

ErodeSummary RunErode(const ErodeOptions& o, const ProgressFn& progress, const MessageFn& message) {
    const auto wallStart = std::chrono::steady_clock::now();
    auto say = [&](const std::string& m) {
        if (message) message(m);
    };
    ErodeSummary summary;
    SceneConfig config = LoadPreset(o.preset);
    for (const std::string& kv : o.overrides) ApplyOverride(config, kv);
    if (o.seed) config.seed = *o.seed;
    if (o.noDissolution) config.sim.dissolution = false;
    if (o.output.empty()) throw UsageError("OUT", "no output given");
    if (!o.input.empty()) RefuseToOverwriteInput(o.output, o.input);
#if defined(STRATA_CORE_ONLY)
    if (!o.renderDir.empty())
        throw UsageError("--render", "this strata was built without OSMesa (STRATA_CORE_ONLY)");
    if (!o.vdbPath.empty())
        throw UsageError("--vdb", "this strata was built without OpenVDB (STRATA_CORE_ONLY)");
#endif

    const bool generated = o.input.empty();
    // Where things go: a directory for generated terrains, beside OUT for an input file.
    const fs::path outDir = generated ? fs::path(o.output) : fs::path(o.output).parent_path();
    const std::string heightmapPath =
        generated ? (outDir / ("heightmap" + MaskExtension())).string() : o.output;
    const std::string masksDir =
        !o.masksDir.empty() ? o.masksDir : (generated ? (outDir / "masks").string() : "");
    const std::string stem = generated ? (outDir / "run").string() : o.output;
    CheckOutputs(o, outDir, heightmapPath);

    const Backend backend = ResolveBackend(o.device);
    summary.device = DeviceDescription(backend);
    const Heightfield terrain = LoadTerrain(o, config);
    UseAutoSpacingOnInput(config, o.preset, o.overrides, !generated);
    summary.plan = PlanErode(config, terrain, backend);
    say(summary.plan.Text());
    if (generated) fs::create_directories(outDir);
    if (progress) progress({"sampling", 0.0, 0.0, config.sim.duration, 0});
    RasterTopLoader rasterTops;
#if !defined(STRATA_CORE_ONLY)
    // A raster layer top is read like the terrain and must cover the same grid.
    rasterTops = [&](const LayerSpec& l) -> std::function<double(double, double)> {
        auto top = std::make_shared<Heightfield>(ReadHeightfield(l.rasterPath));
        if (top->width != terrain.width || top->height != terrain.height)
            throw Error(l.presetKey + ".top_raster",
                        l.rasterPath + " is " + std::to_string(top->width) + " x " +
                            std::to_string(top->height) + " but the terrain is " +
                            std::to_string(terrain.width) + " x " + std::to_string(terrain.height));
        top->cellSizeX = terrain.cellSizeX;
        top->cellSizeY = terrain.cellSizeY;
        const double offset = config.input.heightOffset;
        return [top, offset](double x, double y) { return SampleHeight(*top, x, y) + offset; };
    };
#endif
    BuiltScene scene = BuildScene(config, terrain, backend, 0, rasterTops);
    summary.counts = scene.counts;
    {
        std::ostringstream m;
        m << "scene " << config.name << ": " << scene.counts.fluid << " fluid + "
          << scene.counts.solute << " erodible rock + " << scene.counts.shell << " rock shell + "
          << scene.counts.boundary << " wall particles, " << scene.counts.bytes / (1 << 20)
          << " MiB on " << summary.device;
        say(m.str());
        for (const std::string& thin : scene.thinLayers)
            say("warning: layer '" + thin + "' is thinner than the rock spacing " +
                std::to_string(scene.lattice.spacing) + " m somewhere: it is sampled coarsely");
    }

    const std::string renderDir =
        !o.renderDir.empty() ? o.renderDir : (generated ? (outDir / "render").string() : "");
#if !defined(STRATA_CORE_ONLY)
    // Strata colour of a point in the terrain's local frame (render z = raw terrain height).
    const double offset = config.input.heightOffset;
    const render::ColorFn strataColour = [&](double x, double y, double z) {
        const double s = SampleHeight(terrain, x, y);
        const int layer = scene.strata.LayerAt(x, y, z + offset, s == s ? s + offset : z + offset);
        return scene.strata.layers()[size_t(layer)].colour;
    };
    std::optional<render::TimeLapseWriter> frames;
    if (!renderDir.empty() && config.sim.frameInterval > 0) {
        render::RenderOptions view;
        view.width = 640;
        view.height = 480;
        view.camera.azimuthDeg = 210.0;
        view.camera.elevationDeg = 30.0;
        view.water = render::Water{config.water.level - offset};
        frames.emplace((fs::path(renderDir) / "frames").string(), view, config.sim.frameInterval);
    }
    double nextFrame = 0.0;
#endif

    Simulation sim(scene.sim, scene.particles);
    const double duration = config.sim.dissolution ? config.sim.duration : 0.0;
    sim.AdvanceTo(duration, [&](const Simulation& s) {
#if !defined(STRATA_CORE_ONLY)
        if (frames && s.time() >= nextFrame) {
            nextFrame += config.sim.frameInterval;
            const ErodedSurface now = ComputeErodedSurface(scene, s.Snapshot());
            if (auto path = frames->Update(s.time(), ErodedHeightfield(terrain, now), strataColour))
                summary.written.push_back(*path);
        }
#endif
        if (!progress) return true;
        return progress({"simulating", duration > 0 ? s.time() / duration : 1.0, s.time(), duration,
                         s.stats().steps});
    });
    summary.steps = sim.stats();
    const HostParticles final = sim.Snapshot();

    if (progress) progress({"exporting", 0.0, summary.steps.time, duration, summary.steps.steps});
    summary.eroded = ComputeErodedSurface(scene, final);
    summary.arch = FindArch(summary.eroded.solid);
    summary.detached = FindDetachedRock(summary.eroded.solid);
    summary.config = config;

    // Heightmap at the input's own resolution and georeferencing.
    const Heightfield eroded = ErodedHeightfield(terrain, summary.eroded);
#if defined(STRATA_CORE_ONLY)
    WriteRawHeightfield(eroded, heightmapPath);
#else
    HeightfieldWriteOptions w;
    w.format = o.format;
    w.creationOptions = o.creationOptions;
    const HeightfieldWriteReport report = WriteHeightfield(eroded, heightmapPath, w);
    if (report.quantised) {
        std::ostringstream m;
        m << "heightmap quantised to " << report.format << ": height = " << report.rangeMin
          << " + v / 65535 * " << (report.rangeMax - report.rangeMin) << " m";
        say(m.str());
    }
#endif
    summary.written.push_back(heightmapPath);
    if (generated) {
        const std::string before = (outDir / ("terrain_before" + MaskExtension())).string();
#if defined(STRATA_CORE_ONLY)
        WriteRawHeightfield(terrain, before);
#else
        WriteHeightfield(terrain, before, {});
#endif
        summary.written.push_back(before);
    }

    if (!masksDir.empty()) {
        fs::create_directories(masksDir);
        const ErodedSurface& e = summary.eroded;
        const std::string ext = MaskExtension();
        WriteMask(terrain, ToInputGrid(terrain, e, e.surfaceLowering, 0.0f),
                  (fs::path(masksDir) / ("erosion_depth" + ext)).string(), summary.written);
        WriteMask(terrain, ToInputGrid(terrain, e, e.dissolvedThickness, 0.0f),
                  (fs::path(masksDir) / ("dissolved_thickness" + ext)).string(), summary.written);
        WriteMask(terrain, ToInputGrid(terrain, e, e.exposedLayer, -1.0f),
                  (fs::path(masksDir) / ("exposed_layer" + ext)).string(), summary.written);
        for (size_t l = 0; l + 1 < e.dissolvedPerLayer.size(); ++l)
            WriteMask(
                terrain, ToInputGrid(terrain, e, e.dissolvedPerLayer[l], 0.0f),
                (fs::path(masksDir) / ("dissolved_" + SafeName(e.layers[l].name) + ext)).string(),
                summary.written);
    }

#if !defined(STRATA_CORE_ONLY)
    const std::string vdbPath =
        !o.vdbPath.empty() ? o.vdbPath : (generated ? (outDir / "solid.vdb").string() : "");
    if (!vdbPath.empty()) {
        const OccupancyGrid& g = summary.eroded.solid;
        std::vector<std::array<float, 3>> points;
        for (int k = 0; k < g.nz; ++k)
            for (int j = 0; j < g.ny; ++j)
                for (int i = 0; i < g.nx; ++i)
                    if (g.At(i, j, k))
                        points.push_back({float(g.originX + (i + 0.5) * g.voxel),
                                          float(g.originY + (j + 0.5) * g.voxel),
                                          float(g.originZ + (k + 0.5) * g.voxel)});
        VdbExportOptions v;
        v.metadata["strata_preset"] = config.name;
        v.metadata["crs_wkt"] = terrain.geo.crsWkt;
        std::ostringstream gt;
        gt.precision(17);
        for (double c : terrain.geo.geotransform) gt << c << " ";
        v.metadata["geotransform"] = gt.str();
        v.metadata["local_origin"] =
            "x = geotransform origin (first column), y = last row; z = height (m)";
        WriteSolidVdb(vdbPath, points, g.voxel, nullptr, v);
        summary.written.push_back(vdbPath);
    }
    if (!renderDir.empty()) {
        ErodeRenderInputs r;
        r.before = &terrain;
        r.after = &eroded;
        r.dissolvedThickness =
            ToInputGrid(terrain, summary.eroded, summary.eroded.dissolvedThickness, 0.0f);
        r.strataColour = strataColour;
        r.vdbPath = vdbPath;
        r.waterLevel = config.water.level - offset;
        WriteErodeRenders(renderDir, r, summary.written);
    }
#endif

    WriteFileAtomically(stem + ".config.toml", WriteEffectiveConfig(config));
    summary.written.push_back(stem + ".config.toml");
    summary.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    WriteFileAtomically(stem + ".summary.txt", summary.Text());
    summary.written.push_back(stem + ".summary.txt");
    return summary;
}

}  // namespace strata

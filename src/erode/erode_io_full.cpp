// The full build's erode IO: GDAL rasters in and out, the solid as OpenVDB, OSMesa renders.
#include <filesystem>
#include <memory>
#include <sstream>

#include "render/frame_writer.h"
#include "src/common/error.h"
#include "src/erode/erode_io.h"
#include "src/erode/erode_renders.h"
#include "src/erode/raw_terrain.h"
#include "src/export/vdb_solid.h"
#include "src/terrain/gdal_heightfield.h"

namespace strata {

struct ErodeSolid {
    openvdb::FloatGrid::Ptr levelSet;  ///< SolidLevelSet of the eroded surface's solid
};

namespace {

namespace fs = std::filesystem;

HeightfieldWriteOptions WriteOptionsOf(const ErodeOptions& o,
                                       const WriteProgressFn& progress = {}) {
    HeightfieldWriteOptions w;
    w.format = o.format;
    w.creationOptions = o.creationOptions;
    w.progress = progress;
    return w;
}

/// The strata colour of a point in the terrain's local frame (render z = raw terrain height).
render::ColorFn StrataColour(const ErodeScene& s) {
    const double offset = s.config.input.heightOffset;
    return [&s, offset](double x, double y, double z) {
        const double h = SampleHeight(s.terrain, x, y);
        const int layer =
            s.scene.strata.LayerAt(x, y, z + offset, h == h ? h + offset : z + offset);
        return s.scene.strata.layers()[size_t(layer)].colour;
    };
}

/// The eroded surface, strata-coloured, in DIR/frames/ every sim.frame_interval.
class ErodeTimeLapse final : public ErodeFrames {
  public:
    ErodeTimeLapse(const std::string& dir, const ErodeScene& s, std::vector<std::string>& written)
        : s_(s),
          written_(written),
          colour_(StrataColour(s)),
          dir_((fs::path(dir) / "frames").string()),
          frames_(dir_, View(s), s.config.sim.frameInterval) {}

    void Observe(const Simulation& sim) override {
        // The eroded surface costs a reconstruction: only for a frame that is due.
        if (!frames_.Due(sim.time())) return;
        const ErodedSurface now = ComputeErodedSurface(s_.scene, sim.Snapshot());
        if (auto path = frames_.Update(sim.time(), ErodedHeightfield(s_.terrain, now), colour_))
            written_.push_back(*path);
    }
    std::string State() const override { return frames_.SaveState(); }
    void Restore(const std::string& state, const std::string& source) override {
        frames_.RestoreState(state, source);
        for (int frame = 0; frame < frames_.NextFrame(); ++frame)
            written_.push_back(render::TimeLapseWriter::FramePath(dir_, frame));
    }

  private:
    static render::RenderOptions View(const ErodeScene& s) {
        render::RenderOptions view;
        view.width = 640;
        view.height = 480;
        view.camera.azimuthDeg = 210.0;
        view.camera.elevationDeg = 30.0;
        view.water = StillWaterDrawn(s.config);
        return view;
    }

    const ErodeScene& s_;
    std::vector<std::string>& written_;
    render::ColorFn colour_;
    std::string dir_;  ///< before frames_, which is made from it
    render::TimeLapseWriter frames_;
};

class FullIo final : public ErodeIo {
  public:
    bool WritesSolids() const override { return true; }
    bool WritesRenders() const override { return true; }
    std::string MaskExtension() const override { return ".tif"; }

    Heightfield ReadTerrain(const ErodeOptions& o, const SceneConfig& config) const override {
        if (IsRawHeightfieldPath(o.input))
            return ReadRawTerrain(o.input, config.input, o.srcWin || o.projWin);
        HeightfieldReadOptions r;
        r.band = config.input.band;
        r.srcWin = o.srcWin;
        r.projWin = o.projWin;
        if (config.input.verticalMax > config.input.verticalMin)
            r.verticalRange = std::make_pair(config.input.verticalMin, config.input.verticalMax);
        return ReadHeightfield(o.input, r);
    }

    void ReadRiverMask(SceneConfig& config, const Heightfield& terrain) const override {
        RiverSettings& r = config.water.river;
        if (config.water.fill != "river" || r.source != "mask") return;
        if (r.mask.empty())
            throw UsageError("water.river_mask",
                             "water.river_source = mask needs a raster of sources");
        const Heightfield m = ReadHeightfield(r.mask);
        if (m.width != terrain.width || m.height != terrain.height)
            throw Error("water.river_mask", r.mask + " is " + std::to_string(m.width) + " x " +
                                                std::to_string(m.height) + " but the terrain is " +
                                                std::to_string(terrain.width) + " x " +
                                                std::to_string(terrain.height));
        r.maskSources.clear();
        for (size_t i = 0; i < m.z.size(); ++i)
            if (m.valid[i] && m.z[i] > 0) r.maskSources.push_back(uint32_t(i));
    }

    RasterTopLoader RasterTops(const SceneConfig& config,
                               const Heightfield& terrain) const override {
        // A raster layer top is read like the terrain and must cover the same grid.
        const double offset = config.input.heightOffset;
        return [&terrain, offset](const LayerSpec& l) -> std::function<double(double, double)> {
            auto top = std::make_shared<Heightfield>(ReadHeightfield(l.rasterPath));
            if (top->width != terrain.width || top->height != terrain.height)
                throw Error(l.presetKey + ".top_raster",
                            l.rasterPath + " is " + std::to_string(top->width) + " x " +
                                std::to_string(top->height) + " but the terrain is " +
                                std::to_string(terrain.width) + " x " +
                                std::to_string(terrain.height));
            top->cellSizeX = terrain.cellSizeX;
            top->cellSizeY = terrain.cellSizeY;
            return [top, offset](double x, double y) { return SampleHeight(*top, x, y) + offset; };
        };
    }

    void CheckHeightmapOutput(const ErodeOptions& o, const std::string& path) const override {
        CheckHeightfieldOutput(path, WriteOptionsOf(o));
    }

    void WriteHeightmap(const Heightfield& h, const std::string& path, const ErodeOptions& o,
                        const MessageFn& say, const WriteProgressFn& progress) const override {
        const HeightfieldWriteReport report =
            WriteHeightfield(h, path, WriteOptionsOf(o, progress));
        if (report.quantised && say) {
            std::ostringstream m;
            m << "heightmap quantised to " << report.format << ": height = " << report.rangeMin
              << " + v / 65535 * " << (report.rangeMax - report.rangeMin) << " m";
            say(m.str());
        }
    }

    void WriteTerrain(const Heightfield& h, const std::string& path,
                      const WriteProgressFn& progress) const override {
        HeightfieldWriteOptions w;
        w.progress = progress;
        WriteHeightfield(h, path, w);
    }

    void WriteMask(const Heightfield& like, const std::vector<float>& values,
                   const std::string& path, const WriteProgressFn& progress) const override {
        WriteFloatMask(like, values, path, -9999.0f, progress);
    }

    std::shared_ptr<const ErodeSolid> WriteSolid(const std::string& path, const ErodeScene& s,
                                                 const ErodedSurface& eroded) const override {
        VdbExportOptions v;
        v.metadata["strata_preset"] = s.config.name;
        v.metadata["crs_wkt"] = s.terrain.geo.crsWkt;
        std::ostringstream gt;
        gt.precision(17);
        for (double c : s.terrain.geo.geotransform) gt << c << " ";
        v.metadata["geotransform"] = gt.str();
        v.metadata["local_origin"] =
            "x = geotransform origin (first column), y = last row; z = height (m)";
        auto solid = std::make_shared<ErodeSolid>();
        solid->levelSet = SolidLevelSet(eroded.solid, v, path);
        WriteVdb(path, {solid->levelSet});
        return solid;
    }

    void WriteRenders(const std::string& dir, const ErodeSolid* solid, const ErodeScene& s,
                      const ErodedSurface& eroded, const Heightfield& after,
                      std::vector<std::string>& written) const override {
        ErodeRenderInputs r;
        r.before = &s.terrain;
        r.after = &after;
        r.dissolvedThickness = ToInputGrid(s.terrain, eroded, eroded.dissolvedThickness, 0.0f);
        r.strataColour = StrataColour(s);
        if (solid) r.solid = solid->levelSet;
        r.water = StillWaterDrawn(s.config);
        WriteErodeRenders(dir, r, written);
    }

    std::unique_ptr<ErodeFrames> FrameWriter(const std::string& dir, const ErodeScene& s,
                                             std::vector<std::string>& written) const override {
        return std::make_unique<ErodeTimeLapse>(dir, s, written);
    }
};

}  // namespace

const ErodeIo& ThisBuildsIo() {
    static const FullIo io;
    return io;
}

}  // namespace strata

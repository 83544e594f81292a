// The core-only build's erode IO: built-in terrains, raw .r16/.r32 heightmaps and masks.
#include "src/common/error.h"
#include "src/erode/erode_io.h"
#include "src/erode/raw_terrain.h"
#include "src/terrain/raw_heightfield.h"

namespace strata {

namespace {

class CoreOnlyIo final : public ErodeIo {
  public:
    bool WritesSolids() const override { return false; }
    bool WritesRenders() const override { return false; }
    std::string MaskExtension() const override { return ".r32"; }

    Heightfield ReadTerrain(const ErodeOptions& o, const SceneConfig& config) const override {
        if (IsRawHeightfieldPath(o.input))
            return ReadRawTerrain(o.input, config.input, o.srcWin || o.projWin);
        throw UsageError(o.input,
                         "this strata was built without GDAL (STRATA_CORE_ONLY): it reads raw "
                         ".r16 / .r32 heightfields and the presets' built-in terrains");
    }
    void ReadRiverMask(SceneConfig& config, const Heightfield&) const override {
        if (config.water.fill == "river" && config.water.river.source == "mask")
            throw UsageError("water.river_mask",
                             "this strata was built without GDAL (STRATA_CORE_ONLY): it reads "
                             "no source mask");
    }
    RasterTopLoader RasterTops(const SceneConfig&, const Heightfield&) const override { return {}; }
    void CheckHeightmapOutput(const ErodeOptions&, const std::string&) const override {}

    void WriteHeightmap(const Heightfield& h, const std::string& path, const ErodeOptions&,
                        const MessageFn&, const WriteProgressFn&) const override {
        WriteRawHeightfield(h, path);
    }
    void WriteTerrain(const Heightfield& h, const std::string& path,
                      const WriteProgressFn&) const override {
        WriteRawHeightfield(h, path);
    }
    void WriteMask(const Heightfield& like, const std::vector<float>& values,
                   const std::string& path, const WriteProgressFn&) const override {
        Heightfield m = like;
        m.z = values;
        WriteRawHeightfield(m, path);
    }
    std::shared_ptr<const ErodeSolid> WriteSolid(const std::string& path, const ErodeScene&,
                                                 const ErodedSurface&) const override {
        throw UsageError(path, "this strata was built without OpenVDB (STRATA_CORE_ONLY)");
    }
    void WriteRenders(const std::string& dir, const ErodeSolid*, const ErodeScene&,
                      const ErodedSurface&, const Heightfield&,
                      std::vector<std::string>&) const override {
        throw UsageError(dir, "this strata was built without OSMesa (STRATA_CORE_ONLY)");
    }
    std::unique_ptr<ErodeFrames> FrameWriter(const std::string&, const ErodeScene&,
                                             std::vector<std::string>&) const override {
        return nullptr;
    }
};

}  // namespace

const ErodeIo& ThisBuildsIo() {
    static const CoreOnlyIo io;
    return io;
}

}  // namespace strata

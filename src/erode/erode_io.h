// What this build can read and write for the erode job, behind one interface: the full build
// (GDAL, OpenVDB, OSMesa: erode_io_full.cpp) or the core-only build (raw .r16/.r32 only:
// erode_io_core.cpp). CMake compiles exactly one of them, so no stage of the job needs #if.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cuda/simulation.h"
#include "src/erode/erode_run.h"
#include "src/scene/scene_builder.h"

namespace strata {

/// Everything a writer may need about a finished (or running) scene.
struct ErodeScene {
    const SceneConfig& config;
    const BuiltScene& scene;
    const Heightfield& terrain;  ///< the input (or generated) terrain
};

/// Time-lapse frames of a running simulation: one every sim.frame_interval of simulated time,
/// each path added to the `written` list the writer was made with.
class ErodeFrames {
  public:
    virtual ~ErodeFrames() = default;
    /// After every step: renders the frame that is due, if one is.
    virtual void Observe(const Simulation& sim) = 0;
    /// What the writer keeps between frames, as the text a checkpoint carries.
    virtual std::string State() const = 0;
    /// Goes on from State()'s text of the run being resumed, whose earlier frames are added to
    /// `written` (as paths in this writer's folder); throws strata::Error(source) for a text
    /// that is no writer state.
    virtual void Restore(const std::string& state, const std::string& source) = 0;
};

/// The eroded solid as this build writes and draws it (the full build's OpenVDB level set,
/// defined in erode_io_full.cpp): made once, in memory, for the .vdb file and the solid render.
struct ErodeSolid;

class ErodeIo {
  public:
    virtual ~ErodeIo() = default;

    virtual bool WritesSolids() const = 0;   ///< --vdb
    virtual bool WritesRenders() const = 0;  ///< --render, time-lapse frames
    virtual std::string MaskExtension() const = 0;

    /// The input heightfield (a window of it with -srcwin / -projwin).
    virtual Heightfield ReadTerrain(const ErodeOptions& o, const SceneConfig& config) const = 0;
    /// water.river_source = mask: reads water.river_mask (the terrain's size) into
    /// water.river.maskSources, the cells > 0; nothing for other sources.
    virtual void ReadRiverMask(SceneConfig& config, const Heightfield& terrain) const = 0;
    /// Loads `top_raster` layer tops on the terrain's grid ({} where the build reads none).
    virtual RasterTopLoader RasterTops(const SceneConfig& config,
                                       const Heightfield& terrain) const = 0;
    /// Throws when the heightmap could not be written (format, creation options).
    virtual void CheckHeightmapOutput(const ErodeOptions& o, const std::string& path) const = 0;

    /// The writers of rasters: `progress` hears the fraction of the write done where the
    /// format reports one (GDAL's).
    virtual void WriteHeightmap(const Heightfield& h, const std::string& path,
                                const ErodeOptions& o, const MessageFn& say,
                                const WriteProgressFn& progress) const = 0;
    virtual void WriteTerrain(const Heightfield& h, const std::string& path,
                              const WriteProgressFn& progress) const = 0;
    virtual void WriteMask(const Heightfield& like, const std::vector<float>& values,
                           const std::string& path, const WriteProgressFn& progress) const = 0;
    /// Writes the eroded solid to `path` and hands it back for the renders.
    virtual std::shared_ptr<const ErodeSolid> WriteSolid(const std::string& path,
                                                         const ErodeScene& s,
                                                         const ErodedSurface& eroded) const = 0;
    /// The renders into `dir`, with the solid's where `solid` is non-null.
    virtual void WriteRenders(const std::string& dir, const ErodeSolid* solid, const ErodeScene& s,
                              const ErodedSurface& eroded, const Heightfield& after,
                              std::vector<std::string>& written) const = 0;
    /// The time-lapse frames of the run, into `dir` (nullptr where the build renders none).
    virtual std::unique_ptr<ErodeFrames> FrameWriter(const std::string& dir, const ErodeScene& s,
                                                     std::vector<std::string>& written) const = 0;
};

/// The reader and writers of this build.
const ErodeIo& ThisBuildsIo();

}  // namespace strata

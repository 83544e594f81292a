// RunErode: the `strata erode` job as a library call (heightmap in, eroded heightmap out).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "src/erode/erode_plan.h"
#include "src/erode/progress.h"
#include "src/export/eroded_surface.h"
#include "src/export/solid_topology.h"
#include "src/scene/scene_config.h"

namespace strata {

struct ErodeOptions {
    std::string input;   ///< heightfield file; empty: the preset generates its terrain
    std::string output;  ///< eroded heightmap file, or the output directory without input
    std::string preset = "coastal-arch";
    std::vector<std::string> overrides;        ///< --set key=value
    std::string format;                        ///< -of (GDAL driver); "" = from the extension
    std::vector<std::string> creationOptions;  ///< -co NAME=VALUE
    std::string masksDir, vdbPath, renderDir;
    std::string device = "auto";
    std::optional<uint32_t> seed;
    bool noDissolution = false;
    std::optional<std::array<int, 4>> srcWin;
    std::optional<std::array<double, 4>> projWin;
};

struct ErodeSummary {
    SceneConfig config;
    ErodePlan plan;  ///< the spacing chosen and the estimate made before building
    SceneEstimate counts;
    TimeStepStats steps;
    double wallSeconds = 0.0;
    std::string device;
    ErodedSurface eroded;
    ArchReport arch;
    DetachedRock detached;             ///< rock cut loose by the erosion (left in place)
    std::vector<std::string> written;  ///< every file written
    std::string Text() const;          ///< the run summary (also written beside the outputs)
};

/// Runs the whole job. Throws strata::Error / UsageError (nothing is written on error before
/// the simulation finishes; outputs are written atomically).
ErodeSummary RunErode(const ErodeOptions& options, const ProgressFn& progress,
                      const MessageFn& message);

}  // namespace strata

// `strata info IN`: what a heightfield holds, and what strata would make of it at a preset's
// resolution.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>

#include "src/cli/full_commands.h"
#include "src/cli/option_checks.h"
#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/erode/erode_io.h"
#include "src/erode/erode_plan.h"
#include "src/erode/erode_run.h"
#include "src/erode/lake.h"
#include "src/erode/preset_fit.h"
#include "src/erode/raw_terrain.h"
#include "src/erode/river.h"
#include "src/params/preset_io.h"
#include "src/terrain/gdal_heightfield.h"
#include "src/terrain/heightfield_info.h"

namespace strata::cli {

namespace {

/// What `strata info` was given.
struct InfoOptions {
    std::string input, preset = ErodeOptions{}.preset;  // strata erode's default
    int band = 1;
    std::vector<double> verticalRange;
    std::vector<std::string> sets;
    std::string device = "cpu";
    std::vector<int> srcWin;
    std::vector<double> projWin;
};

/// The preset with the --set overrides, --band and --vertical-range applied (`bandGiven`,
/// `rangeGiven`: whether those two were on the command line).
SceneConfig InfoConfig(const InfoOptions& opts, bool bandGiven, bool rangeGiven) {
    SceneConfig config = LoadPreset(opts.preset);
    for (const std::string& s : opts.sets) ApplyOverride(config, s);
    if (bandGiven) config.input.band = opts.band;
    if (rangeGiven) {
        config.input.verticalMin = opts.verticalRange[0];
        config.input.verticalMax = opts.verticalRange[1];
    }
    return config;
}

/// The input heightfield, read as strata erode would read it.
Heightfield ReadInfoInput(const InfoOptions& opts, const SceneConfig& config) {
    if (IsRawHeightfieldPath(opts.input))
        return ReadRawTerrain(opts.input, config.input,
                              !opts.srcWin.empty() || !opts.projWin.empty());
    HeightfieldReadOptions read;
    read.band = config.input.band;
    if (config.input.verticalMin != 0.0 || config.input.verticalMax != 0.0)
        read.verticalRange = {config.input.verticalMin, config.input.verticalMax};
    if (opts.srcWin.size() == 4)
        read.srcWin = {opts.srcWin[0], opts.srcWin[1], opts.srcWin[2], opts.srcWin[3]};
    if (opts.projWin.size() == 4)
        read.projWin = {opts.projWin[0], opts.projWin[1], opts.projWin[2], opts.projWin[3]};
    return ReadHeightfield(opts.input, read);
}

/// Lake seeds for water.fill = lake: Priority-Flood is O(cells), ~1 s per 16 M cells.
void PrintLakeSeeds(const Heightfield& hf, const SceneConfig& config) {
    if (hf.CellCount() > (size_t(1) << 24)) return;
    const std::string seeds = DescribeLakeSeeds(hf, config.input.heightOffset, 5);
    std::cout << (seeds.empty() ? "closed basins: none (no lake seeds)\n"
                                : "closed basins, largest first (lake seeds: --set "
                                  "water.fill=lake --set water.lake_col=C --set "
                                  "water.lake_row=R):\n" +
                                      seeds);
}

/// The sim grid and the plan strata erode would make, or why it would refuse.
void PrintPlan(SceneConfig& config, const InfoOptions& opts, const Heightfield& hf) {
    UseAutoSpacingOnInput(config, opts.preset, opts.sets, true);
    const Backend backend = ResolveBackend(opts.device);
    try {
        const ErodePlan plan = PlanErode(config, hf, backend);
        const ScenePlan& p = plan.choice.plan;
        std::cout << "sim grid at sim.spacing " << FormatNumber(p.spacing, 6)
                  << " m: " << p.columnsX << " x " << p.columnsY << " rock columns, " << p.simLayers
                  << " layers deep\n"
                  << plan.Text() << "\n";
    } catch (const Error& e) {
        std::cout << "plan: refused: " << e.what() << "\n";
    }
}

/// The command's work: the heightfield described, then what the preset would make of it.
void RunInfo(const InfoOptions& opts, bool bandGiven, bool rangeGiven) {
    SceneConfig config = InfoConfig(opts, bandGiven, rangeGiven);
    const Heightfield hf = ReadInfoInput(opts, config);
    std::cout << DescribeHeightfield(hf);

    // The simulated area spans the cell centres, as SceneBuilder samples it.
    const double sizeX = (hf.width - 1) * hf.cellSizeX, sizeY = (hf.height - 1) * hf.cellSizeY;
    std::cout << "extent: " << FormatNumber(sizeX, 6) << " x " << FormatNumber(sizeY, 6) << " m\n";
    if (config.layers.empty()) {
        std::cout << "plan: preset '" << opts.preset << "' has no [[layers]] to sample\n";
        return;
    }
    const PresetFit fit = FitToInput(
        config, opts.preset,
        [&](SceneConfig& c) {
            for (const std::string& kv : opts.sets) ApplyOverride(c, kv);
            c.input.band = config.input.band;
            c.input.verticalMin = config.input.verticalMin;
            c.input.verticalMax = config.input.verticalMax;
        },
        hf);
    std::cout << fit.Text() << "\n";
    PrintLakeSeeds(hf, config);
    try {
        if (const std::string lake = ResolveLake(config, hf); !lake.empty())
            std::cout << lake << "\n";
        ThisBuildsIo().ReadRiverMask(config, hf);
        if (const std::string river = ResolveRiver(config, hf); !river.empty())
            std::cout << river << "\n";
    } catch (const Error& e) {
        std::cout << "plan: refused: " << e.what() << "\n";
        return;
    }
    PrintPlan(config, opts, hf);
}

}  // namespace

void AddInfoCommand(CLI::App& app, GlobalOptions& /*global*/) {
    auto opts = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand(
        "info", "Describe a heightfield and the simulation a preset would make of it");
    sub->add_option("input", opts->input, "Heightfield: any GDAL raster, or .r16/.r32")->required();
    CLI::Option* band = sub->add_option("--band", opts->band, "Band to read (default: input.band)")
                            ->check(CLI::PositiveNumber);
    CLI::Option* range =
        sub->add_option("--vertical-range", opts->verticalRange,
                        "Heights (m) of value 0 and of the largest value, for PNG / integer "
                        "rasters (default: input.vertical_min, input.vertical_max)")
            ->expected(2)
            ->type_name("MIN MAX");
    sub->add_option("--preset", opts->preset,
                    "Preset (built-in name or .toml) whose resolution and layers to use for the "
                    "estimate, as strata erode would")
        ->capture_default_str();
    sub->add_option("--set", opts->sets,
                    "Override a preset key: KEY=VALUE (repeatable; keys: strata presets --help)")
        ->allow_extra_args(false);  // one KEY=VALUE each: the input may follow
    AddDeviceOption(sub, opts->device);
    sub->add_option("--srcwin", opts->srcWin,
                    "Pixel window, as strata erode reads it: xoff yoff xsize ysize")
        ->expected(4);
    sub->add_option("--projwin", opts->projWin,
                    "Georeferenced window, as strata erode reads it: ulx uly lrx lry")
        ->expected(4);
    sub->callback([opts, band, range] { RunInfo(*opts, bool(*band), bool(*range)); });
}

}  // namespace strata::cli

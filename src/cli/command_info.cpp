// `strata info IN`: what a heightfield holds, and what strata would make of it at a preset's
// resolution.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>

#include "src/cli/commands.h"
#include "src/common/error.h"
#include "src/params/preset_io.h"
#include "src/scene/scene_builder.h"
#include "src/terrain/gdal_heightfield.h"
#include "src/terrain/heightfield_info.h"

namespace strata::cli {

namespace {
/// Beyond this many columns `info` skips the estimate: it would sample the whole lattice.
constexpr uint64_t kMaxEstimatedColumns = 20'000'000;

std::string Number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}
}  // namespace

void AddInfoCommand(CLI::App& app, GlobalOptions& /*global*/) {
    struct Options {
        std::string input, preset;
        int band = 1;
        std::vector<double> verticalRange;
        std::vector<std::string> sets;
    };
    auto opts = std::make_shared<Options>();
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
                    "estimate");
    sub->add_option("--set", opts->sets,
                    "Override a preset key: KEY=VALUE (repeatable; keys: strata presets --help)")
        ->allow_extra_args(false);  // one KEY=VALUE each: the input may follow
    sub->callback([opts, band, range] {
        SceneConfig config = opts->preset.empty() ? SceneConfig{} : LoadPreset(opts->preset);
        for (const std::string& s : opts->sets) ApplyOverride(config, s);
        if (*band) config.input.band = opts->band;
        if (*range) {
            config.input.verticalMin = opts->verticalRange[0];
            config.input.verticalMax = opts->verticalRange[1];
        }

        HeightfieldReadOptions read;
        read.band = config.input.band;
        if (config.input.verticalMin != 0.0 || config.input.verticalMax != 0.0)
            read.verticalRange = {config.input.verticalMin, config.input.verticalMax};
        const Heightfield hf = ReadHeightfield(opts->input, read);
        std::cout << DescribeHeightfield(hf);

        const double spacing = config.sim.spacing;
        if (!(spacing > 0.0)) throw UsageError("sim.spacing", "must be positive");
        // The simulated area spans the cell centres, as SceneBuilder samples it.
        const double sizeX = (hf.width - 1) * hf.cellSizeX, sizeY = (hf.height - 1) * hf.cellSizeY;
        const auto columnsX = uint64_t(std::floor(sizeX / spacing));
        const auto columnsY = uint64_t(std::floor(sizeY / spacing));
        const uint64_t columns = columnsX * columnsY;
        std::cout << "extent: " << Number(sizeX) << " x " << Number(sizeY) << " m\n"
                  << "sim grid at sim.spacing " << Number(spacing) << " m: " << columnsX << " x "
                  << columnsY << " columns (" << columns << ")\n";
        if (config.layers.empty()) {
            std::cout << "estimate: needs a preset's layers: give --preset\n";
            return;
        }
        if (columns > kMaxEstimatedColumns) {
            std::cout << "estimate: skipped above " << kMaxEstimatedColumns
                      << " columns: coarsen sim.spacing or crop the input\n";
            return;
        }
        try {
            const SceneEstimate e = EstimateScene(config, hf);
            std::cout << "particles: " << e.fluid << " fluid, " << e.solute << " erodible rock, "
                      << e.shell << " fixed rock, " << e.boundary << " wall (" << e.Total()
                      << " in all)\n"
                      << "memory: " << Number(double(e.bytes) / double(1 << 20)) << " MiB\n";
        } catch (const Error& e) {
            std::cout << "estimate: not possible: " << e.what() << "\n";
        }
    });
}

}  // namespace strata::cli

// `strata erode IN OUT` / `strata erode --preset NAME OUTDIR`: the main job.
#include <iostream>

#include "src/cli/commands.h"
#include "src/cli/option_checks.h"
#include "src/cli/progress_bar.h"
#include "src/common/error.h"
#include "src/common/interrupt.h"
#include "src/erode/erode_run.h"

namespace strata::cli {

void AddErodeCommand(CLI::App& app, GlobalOptions& global) {
    auto o = std::make_shared<ErodeOptions>();
    auto positional = std::make_shared<std::vector<std::string>>();
    auto seed = std::make_shared<int64_t>(-1);
    auto srcwin = std::make_shared<std::vector<int>>();
    auto projwin = std::make_shared<std::vector<double>>();
    auto maxMemory = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "erode", "Erode a heightfield (IN OUT), or a preset's built-in terrain (OUTDIR)");
    sub->add_option("paths", *positional,
                    "IN OUT (heightfield in, eroded heightmap out) or OUTDIR (none with --resume: "
                    "the checkpoint's own)")
        ->expected(0, 2);
    sub->add_option("--preset", o->preset, "Preset name (strata presets list) or TOML file")
        ->capture_default_str();
    sub->add_option("--set", o->overrides, "Override a preset key: --set water.level=3.5")
        ->allow_extra_args(false);
    sub->add_option("--of", o->format, "Output format (GDAL driver short name)");
    sub->add_option("--co", o->creationOptions, "Creation option NAME=VALUE (repeatable)")
        ->allow_extra_args(false);
    sub->add_option("--masks", o->masksDir, "Write masks (erosion depth, exposed layer, ...) here");
    sub->add_option("--vdb", o->vdbPath, "Write the eroded solid as an OpenVDB level set");
    sub->add_option("--render", o->renderDir, "Write PNG renders here");
    AddDeviceOption(sub, o->device);
    sub->add_option("--seed", *seed, "Random seed (strata noise)");
    sub->add_option("--srcwin", *srcwin, "Pixel window: xoff yoff xsize ysize")->expected(4);
    sub->add_option("--projwin", *projwin, "Georeferenced window: ulx uly lrx lry")->expected(4);
    sub->add_flag("--no-dissolution", o->noDissolution,
                  "Run the whole pipeline with dissolution off (output = input)");
    sub->add_option("--max-memory", *maxMemory,
                    "Host memory the run may use (512M, 4G; default: what the machine has "
                    "available): a larger scene is refused before anything is allocated");
    sub->add_option("--checkpoint", o->checkpointDir,
                    "Save the simulation here every sim.checkpoint_interval s of wall time and "
                    "on SIGINT / SIGTERM");
    sub->add_option("--resume", o->resumeDir,
                    "Continue the run checkpointed here (bit-identical to an uninterrupted one)");
    sub->callback([o, positional, seed, srcwin, projwin, maxMemory, &global] {
        if (!maxMemory->empty()) o->maxMemory = ParseMemorySize(*maxMemory, "--max-memory");
        if (positional->size() == 2) {
            o->input = (*positional)[0];
            o->output = (*positional)[1];
        } else if (positional->size() == 1) {
            o->output = (*positional)[0];
        } else if (o->resumeDir.empty()) {
            throw UsageError("OUT", "no output given (strata erode [IN] OUT, or --resume DIR)");
        }
        if (*seed >= 0) o->seed = uint32_t(*seed);
        if (srcwin->size() == 4)
            o->srcWin = {(*srcwin)[0], (*srcwin)[1], (*srcwin)[2], (*srcwin)[3]};
        if (projwin->size() == 4)
            o->projWin = {(*projwin)[0], (*projwin)[1], (*projwin)[2], (*projwin)[3]};
        // SIGINT / SIGTERM stop the run between steps (a final checkpoint, exit 130 / 143).
        const InterruptGuard interrupts;
        o->interrupted = PendingInterrupt;
        ProgressBar bar(global.quiet);
        const ErodeSummary s = RunErode(
            *o, [&](const ProgressInfo& p) { return bar.Update(p); },
            [&](const std::string& m) {
                if (!global.quiet) {
                    bar.Finish();
                    std::cerr << "strata: " << m << "\n";
                }
            });
        bar.Finish();
        std::cout << s.Text();
    });
}

}  // namespace strata::cli

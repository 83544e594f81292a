// `strata presets list|show`: the built-in presets, and every parameter of one with its unit.
#include <iostream>

#include "src/cli/commands.h"
#include "src/common/error.h"
#include "src/params/param_table.h"
#include "src/params/preset_io.h"

namespace strata::cli {

void AddPresetsCommand(CLI::App& app, GlobalOptions& /*global*/) {
    CLI::App* sub = app.add_subcommand("presets", "List the built-in presets or show one in full");
    sub->require_subcommand(1);
    sub->footer(FormatKeyHelp());

    CLI::App* list = sub->add_subcommand("list", "Name and description of every built-in preset");
    list->callback([] {
        const std::vector<std::string> names = BuiltinPresetNames();
        size_t width = 0;
        for (const std::string& n : names) width = std::max(width, n.size());
        for (const std::string& n : names)
            std::cout << n << std::string(width + 2 - n.size(), ' ') << LoadPreset(n).description
                      << "\n";
    });

    struct Options {
        std::string preset;
        std::vector<std::string> sets;
        bool toml = false;
    };
    auto opts = std::make_shared<Options>();
    CLI::App* show = sub->add_subcommand(
        "show", "Every parameter of a preset (value, default, unit, meaning) and its layers");
    show->add_option("preset", opts->preset, "Built-in preset name or .toml file")->required();
    show->add_option("--set", opts->sets, "Override a key first: KEY=VALUE (repeatable)")
        ->allow_extra_args(false);  // one KEY=VALUE each: the preset may follow
    show->add_flag("--toml", opts->toml,
                   "Print the configuration as commented TOML (a start for a new preset)");
    show->callback([opts] {
        SceneConfig config = LoadPreset(opts->preset);
        for (const std::string& s : opts->sets) ApplyOverride(config, s);
        if (opts->toml) {
            std::cout << WriteEffectiveConfig(config);
            return;
        }
        std::cout << config.name << ": " << config.description << "\n\n"
                  << FormatParamTable(config);
    });
}

}  // namespace strata::cli

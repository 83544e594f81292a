// The strata subcommands. Each Add*Command registers a CLI11 subcommand whose callback calls
// library code and throws strata::Error (exit 1) or strata::UsageError (exit 2) on failure.
#pragma once

#include <CLI/CLI.hpp>

namespace strata::cli {

/// Options every subcommand sees.
struct GlobalOptions {
    bool quiet = false;  ///< -q: no progress, only errors and the final summary
};

void AddValidateCommand(CLI::App& app, GlobalOptions& global);
void AddErodeCommand(CLI::App& app, GlobalOptions& global);
void AddPresetsCommand(CLI::App& app, GlobalOptions& global);
void AddCalibrateCommand(CLI::App& app, GlobalOptions& global);

/// The commands of what this build has beyond the core: the build links exactly one of
/// commands_full.cpp (info and render: GDAL, OpenVDB, OSMesa) and commands_core.cpp (none, a
/// STRATA_CORE_ONLY build), as it links one of erode_io_full.cpp and erode_io_core.cpp.
void AddBuildCommands(CLI::App& app, GlobalOptions& global);

}  // namespace strata::cli

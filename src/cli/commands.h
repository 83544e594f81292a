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
#if !defined(STRATA_CORE_ONLY)
void AddInfoCommand(CLI::App& app, GlobalOptions& global);
void AddRenderCommand(CLI::App& app, GlobalOptions& global);
#endif

}  // namespace strata::cli

// The subcommands that need GDAL, OpenVDB and OSMesa: only a full build compiles them
// (commands_full.cpp registers them).
#pragma once

#include "src/cli/commands.h"

namespace strata::cli {

void AddInfoCommand(CLI::App& app, GlobalOptions& global);
void AddRenderCommand(CLI::App& app, GlobalOptions& global);

}  // namespace strata::cli

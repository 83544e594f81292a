// A full build's commands beyond the core: info (GDAL) and render (GDAL, OpenVDB, OSMesa).
#include "src/cli/full_commands.h"

namespace strata::cli {

void AddBuildCommands(CLI::App& app, GlobalOptions& global) {
    AddInfoCommand(app, global);
    AddRenderCommand(app, global);
}

}  // namespace strata::cli

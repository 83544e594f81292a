// A STRATA_CORE_ONLY build's commands beyond the core: none (info and render need GDAL, OpenVDB
// and OSMesa, which it leaves out).
#include "src/cli/commands.h"

namespace strata::cli {

void AddBuildCommands(CLI::App&, GlobalOptions&) {}

}  // namespace strata::cli

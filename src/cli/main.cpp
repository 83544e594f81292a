// strata command line: parses, dispatches to a subcommand, maps errors to exit codes.
#include <iostream>
#include <string>
#include <vector>

#include "src/cli/commands.h"
#include "src/common/error.h"
#include "src/common/exit_status.h"
#include "src/common/version.h"

namespace {
/// GDAL's single-dash long options (-of, -co, -srcwin, -projwin) are spelled with two dashes
/// for CLI11; users may type either.
std::vector<std::string> GdalStyleArguments(int argc, char** argv) {
    std::vector<std::string> args;
    for (int i = argc - 1; i >= 1; --i) {  // CLI11 takes the arguments in reverse order
        std::string a = argv[i];
        if (a == "-of" || a == "-co" || a == "-srcwin" || a == "-projwin") a = "-" + a;
        args.push_back(a);
    }
    return args;
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "strata: erosion of layered rock strata by SPH water (collision-energy dissolution)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("strata ") + strata::StrataVersion(),
                         "The version and the git commit of this build");
    strata::cli::GlobalOptions global;
    app.add_flag("-q,--quiet", global.quiet, "No progress output");
    app.fallthrough();  // -q also after the subcommand (strata erode -q ...), as GDAL's tools
    strata::cli::AddValidateCommand(app, global);
    strata::cli::AddCalibrateCommand(app, global);
    strata::cli::AddErodeCommand(app, global);
    strata::cli::AddPresetsCommand(app, global);
    strata::cli::AddBuildCommands(app, global);
    return strata::ExitStatusOf("strata", [&] {
        try {
            std::vector<std::string> args = GdalStyleArguments(argc, argv);
            app.parse(args);
        } catch (const CLI::ParseError& e) {
            return app.exit(e) == 0 ? strata::kExitOk : strata::kExitUsage;
        }
        return strata::kExitOk;
    });
}

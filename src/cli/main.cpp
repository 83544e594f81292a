// strata command line: parses, dispatches to a subcommand, maps errors to exit codes.
#include <iostream>

#include "src/cli/commands.h"
#include "src/common/error.h"

int main(int argc, char** argv) {
    CLI::App app{"strata: erosion of layered rock strata by SPH water (collision-energy dissolution)"};
    app.require_subcommand(1);
    strata::cli::GlobalOptions global;
    app.add_flag("-q,--quiet", global.quiet, "No progress output");
    strata::cli::AddValidateCommand(app, global);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? strata::kExitOk : strata::kExitUsage;
    } catch (const strata::UsageError& e) {
        std::cerr << "strata: " << e.what() << "\n";
        return strata::kExitUsage;
    } catch (const strata::Error& e) {
        std::cerr << "strata: error: " << e.what() << "\n";
        return strata::kExitFailure;
    } catch (const std::exception& e) {
        std::cerr << "strata: error: " << e.what() << "\n";
        return strata::kExitFailure;
    }
    return strata::kExitOk;
}

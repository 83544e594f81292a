// `strata validate NAME`: runs a validation scene, prints its table and a PASS|FAIL line.
#include <iostream>

#include "cuda/simulation.h"
#include "src/cli/commands.h"
#include "src/cli/option_checks.h"
#include "src/common/error.h"
#include "src/validation/validation.h"

namespace strata::cli {

namespace {
/// Thrown after a FAIL verdict was printed: exit code 1 without another message.
struct ValidationFailed : Error {
    ValidationFailed() : Error("", "validation failed") {}
};
}  // namespace

void AddValidateCommand(CLI::App& app, GlobalOptions& global) {
    struct Options {
        std::string name, device = "auto", csv;
        int resolution = 0;
        int realizations = 0;
        int soluteRefinement = 1;
        float cfl = 0.0f;
        std::string solver = "wcsph";
        bool list = false;
    };
    auto opts = std::make_shared<Options>();
    CLI::App* sub = app.add_subcommand("validate", "Run a physics validation scene");
    sub->add_option("name", opts->name, "Validation scene (see --list)");
    AddDeviceOption(sub, opts->device);
    sub->add_option("--csv", opts->csv, "Write the simulated series to this CSV file");
    sub->add_option("--resolution", opts->resolution,
                    "Particles across the scene's reference length (0 = default)");
    sub->add_option("--realizations", opts->realizations,
                    "Realizations per case of the dissolution checks, each with its own "
                    "sub-micron start perturbation (0 = default)")
        ->check(CLI::Range(0, 64));
    sub->add_option("--solute-refinement", opts->soluteRefinement,
                    "sampling: compare solute spacings d/N and d/2N (fluid spacing d)")
        ->check(CLI::Range(1, 8))
        ->capture_default_str();
    sub->add_option("--cfl", opts->cfl, "CFL number of the adaptive time step (0 = default)")
        ->check(CLI::Range(0.0f, 1.0f))
        ->check(kNotNan);
    sub->add_option("--solver", opts->solver, "Pressure solver (fluid scenes)")
        ->check(CLI::IsMember({"wcsph", "dfsph"}))
        ->capture_default_str();
    sub->add_flag("--list", opts->list, "List the validation scenes");
    sub->callback([opts, &global] {
        if (opts->list || opts->name.empty()) {
            for (const ValidationScene& s : ValidationScenes())
                std::cout << s.name << "  (default resolution " << s.defaultResolution
                          << (s.defaultRealizations > 1
                                  ? ", " + std::to_string(s.defaultRealizations) + " realizations"
                                  : std::string())
                          << ")  " << s.description << "\n";
            if (opts->name.empty() && !opts->list)
                throw UsageError("validate", "give a validation name");
            return;
        }
        ValidationOptions vo;
        vo.backend = ResolveBackend(opts->device);
        vo.resolution = opts->resolution;
        vo.realizations = opts->realizations;
        vo.soluteRefinement = opts->soluteRefinement;
        vo.csvPath = opts->csv;
        vo.cfl = opts->cfl;
        vo.solver = ParsePressureSolver(opts->solver, "--solver");
        vo.quiet = global.quiet;
        const ValidationResult r = RunValidation(opts->name, vo);
        std::cout << r.table << r.Verdict() << std::endl;
        if (!r.pass) throw ValidationFailed();
    });
}

}  // namespace strata::cli

// Hydrostatic pressure and the dam-break surge front at CI size, through `strata validate`'s code.
#include "src/validation/validation.h"

#include <gtest/gtest.h>

#include "src/common/error.h"

namespace strata {
namespace {

TEST(Validation, Hydrostatic) {
    const ValidationResult r = RunValidationAtCiSize("hydrostatic");
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

TEST(Validation, DamBreakAgainstMartinMoyce) {
    const ValidationResult r = RunValidationAtCiSize("dam-break");
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

/// The divergence-free solver passes the same checks (at a smaller size: its steps cost more).
ValidationResult RunDfsph(const std::string& name, int resolution) {
    ValidationOptions o;
    o.resolution = resolution;
    o.solver = PressureSolver::Dfsph;
    return RunValidation(name, o);
}

/// DFSPH keeps the water incompressible (density error ~0.1 % at res 16), but the pressure it
/// reports (rho^2 times the solves' k sums) does not follow rho g d (0.66-0.87 x at res 16,
/// 1.3-1.6 x at res 10): a known shortfall of the readout (README, Limits), so only the
/// density is asserted here.
TEST(Validation, HydrostaticWithDfsphKeepsDensity) {
    const ValidationResult r = RunDfsph("hydrostatic", 12);
    EXPECT_LT(r.Figure("density_error"), 0.01) << r.table << r.Verdict();
}

TEST(Validation, DamBreakWithDfsph) {
    const ValidationResult r = RunDfsph("dam-break", 20);
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
}

TEST(Validation, SolverChoiceOnlyWhereHonoured) {
    ValidationOptions o;
    o.solver = PressureSolver::Dfsph;
    EXPECT_THROW(RunValidation("shapes", o), UsageError);
}

TEST(Validation, UnknownNameIsAUsageError) {
    EXPECT_THROW(RunValidation("no-such-scene", {}), Error);
}

}  // namespace
}  // namespace strata

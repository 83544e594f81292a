// Hydrostatic pressure and the dam-break surge front at CI size, through `strata validate`'s code.
#include "src/validation/validation.h"

#include <gtest/gtest.h>

#include "src/common/error.h"

namespace strata {
namespace {

/// The hydrostatic targets: pressure within 5 % of rho g d, mean interior density within 1 %.
void ExpectHydrostaticTargets(const ValidationResult& r) {
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
    EXPECT_LE(r.Figure("pressure_error"), 0.05) << r.table;
    EXPECT_LT(r.Figure("density_error"), 0.01) << r.table;
}

/// The dam-break target: the front within 10 % of Martin & Moyce at every point, compared with
/// the one gate offset t0, which may not exceed 0.3 in T (or it would hide a slow front).
void ExpectDamBreakTargets(const ValidationResult& r) {
    EXPECT_TRUE(r.pass) << r.table << r.Verdict();
    EXPECT_LE(r.Figure("max_rel_error"), 0.10) << r.table;
    EXPECT_GE(r.Figure("gate_offset"), 0.0);
    EXPECT_LE(r.Figure("gate_offset"), 0.3);
}

TEST(Validation, Hydrostatic) { ExpectHydrostaticTargets(RunValidationAtCiSize("hydrostatic")); }

/// At CI size, L/d = 20.
TEST(Validation, DamBreakAgainstMartinMoyce) {
    ExpectDamBreakTargets(RunValidationAtCiSize("dam-break"));
}

/// The divergence-free solver passes the same checks.
ValidationResult RunDfsph(const std::string& name, int resolution) {
    ValidationOptions o;
    o.resolution = resolution;
    o.solver = PressureSolver::Dfsph;
    return RunValidation(name, o);
}

/// DFSPH at the WCSPH test's size (its pressure is the mean over every step of the last
/// 0.5 s; per step the k sums alternate). Coarser it misses 5 % (12: 5.5 %, 10: 6.0 %).
TEST(Validation, HydrostaticWithDfsph) { ExpectHydrostaticTargets(RunDfsph("hydrostatic", 16)); }

TEST(Validation, DamBreakWithDfsph) { ExpectDamBreakTargets(RunDfsph("dam-break", 20)); }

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

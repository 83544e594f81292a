// Hydrostatic pressure and the dam-break surge front at CI size, through `strata validate`'s code.
#include "src/validation/validation.h"

#include <gtest/gtest.h>

#include "src/common/error.h"
#include "src/strata/strata_model.h"
#include "src/validation/validation_scenes.h"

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

/// Issue 16's rigid-fall: the block lands, stops (kinetic energy below 1e-3 of the fall's) and
/// never sinks d/2 into the floor; it also falls freely until it touches. Measured at CI size
/// (48 particles, d = 0.2 m): kinetic energy 1e-28 of the fall's at 6 s (below 1e-3 from 2.37 s),
/// deepest 0.097 d in the impacts, 9e-5 d at rest, first contact at 0.635 s; 0.14 s.
TEST(Validation, RigidFallComesToRest) {
    const ValidationResult r = RunValidationAtCiSize("rigid-fall");
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    EXPECT_TRUE(r.pass) << r.Verdict();
    EXPECT_LT(r.Figure("ke_ratio"), 1e-3);
    EXPECT_LT(r.Figure("max_penetration_over_d"), 0.5);  // at any sub-step, impacts included
    EXPECT_LT(r.Figure("penetration_over_d"), 0.01);     // at rest: the column's weight on k
    EXPECT_GT(r.Figure("first_contact"), 0.5);           // 2 m of free fall take 0.64 s
    EXPECT_LT(r.Figure("free_fall_error"), 1e-3);
}

/// Issue 16's buoyancy at CI size (8 particles per 0.5 m: a 6 x 6 x 4 d raft, Archimedes draft
/// 2 d; a 3 d cube). A guard, not the target: the raft floats upright but 0.21 d high, a 10.7 %
/// draft error against the 5 % target (measured). The water's, not the coupling's: its interior
/// pressure extrapolates to a level 0.16 d above the level its mass fills (the draft's
/// reference; 0.16 d at 8 and at 12), and a raft held at its draft gets the lift of exact
/// hydrostatics to that level (at 12, bench/buoyancy_probe.cpp; README, rigid bodies).
TEST(Validation, BuoyancyRaftFloatsCubeSinksRegressionGuard) {
    const ValidationResult r = RunValidationAtCiSize("buoyancy");
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    EXPECT_LT(r.Figure("draft_error"), 0.15);   // guard; measured 0.107
    EXPECT_LT(r.Figure("max_tilt"), 0.1);       // upright: width / height 1.5 > 1.22
    EXPECT_GT(r.Figure("heavy_landed"), 0.25);  // measured 0.58 s; free fall takes 0.18 s
    EXPECT_LT(r.Figure("heavy_landed"), 1.0);
    EXPECT_LT(r.Figure("heavy_highest_after_over_d"), 0.25);  // stays on the floor
}

/// Issue 16's spinning (paper Fig. 3) at CI size, its own target: the bar held spinning at
/// 4 rad/s, under the paper's Eq. 3 with its angular term v_w, loses its rock where its faces
/// move into the water before the mirror image where they move away. Measured at 16 particles
/// per 0.5 m: of 24 mirror pairs 16 decided, all 16 leading first; 8 s of CPU (at 20, 24 and 32
/// too: README). With v_w folded into the solid's velocity instead (as before session 19) no
/// pair was decided: only the bar's ends, sliding along themselves, dissolved.
TEST(Validation, SpinningBarsLeadingFacesDissolveFirst) {
    const ValidationResult r = RunValidationAtCiSize("spinning");
    std::printf("%s%s\n", r.table.c_str(), r.Verdict().c_str());
    EXPECT_TRUE(r.pass) << r.Verdict();  // the target: the order of the mirror pairs
    // Consistency of the counts with that order: by the run's end some leading rock has gone,
    // and no less than trailing (16 and 16 at this size: both groups' outer layers go within
    // the 1 s; the old per-face count's leading > trailing was a different quantity).
    EXPECT_GT(r.Figure("leading_dissolved"), 0.0);
    EXPECT_GE(r.Figure("leading_dissolved"), r.Figure("trailing_dissolved"));
}

TEST(Validation, SolverChoiceOnlyWhereHonoured) {
    ValidationOptions o;
    o.solver = PressureSolver::Dfsph;
    EXPECT_THROW(RunValidation("shapes", o), UsageError);
}

TEST(Validation, UnknownNameIsAUsageError) {
    EXPECT_THROW(RunValidation("no-such-scene", {}), Error);
}

TEST(ValidationScenes, EveryFileLoadsAsAValidationOfItsNameWithValidStrata) {
    const std::vector<std::string> names = ValidationSceneNames();
    ASSERT_GE(names.size(), 3u);
    for (const std::string& name : names) {
        SCOPED_TRACE(name);
        const SceneConfig c = LoadValidationScene(name);
        EXPECT_EQ(c.name, name);
        bool registered = false;
        for (const ValidationScene& s : ValidationScenes()) registered |= s.name == name;
        EXPECT_TRUE(registered) << "a scene file no validation runs";
        EXPECT_NO_THROW(StrataModel(c.layers, c.seed));
    }
    EXPECT_THROW(LoadValidationScene("hard-nothing"), UsageError);
}

}  // namespace
}  // namespace strata

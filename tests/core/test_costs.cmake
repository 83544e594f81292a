# The longest tests of tests/core, with their wall seconds (session 15, ctest on the idle 2-core
# machine: only their order matters), so that ctest starts them first (strata_test_costs).
set_tests_properties(HardCases.HundredThousandStepsAtRest PROPERTIES COST 52)
set_tests_properties(Validation.HydrostaticWithDfsph PROPERTIES COST 48)
set_tests_properties(Validation.Hydrostatic PROPERTIES COST 25)
set_tests_properties(Validation.DamBreakWithDfsph PROPERTIES COST 19)
set_tests_properties(Validation.BuoyancyRaftFloatsCubeSinksRegressionGuard PROPERTIES COST 16)
set_tests_properties(Validation.DamBreakAgainstMartinMoyce PROPERTIES COST 15)
set_tests_properties(Validation.SpinningBarsLeadingFacesDissolveFirst PROPERTIES COST 12)

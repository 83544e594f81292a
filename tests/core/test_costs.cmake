# The longest tests of strata_core_tests, with their wall seconds on an idle 2-core machine
# (approximate: only their order matters), so that ctest starts them first (strata_test_costs).
set_tests_properties(Validation.Hydrostatic Validation.HydrostaticWithDfsph PROPERTIES COST 100)
set_tests_properties(Validation.BuoyancyRaftFloatsCubeSinksRegressionGuard PROPERTIES COST 67)
set_tests_properties(Validation.DamBreakAgainstMartinMoyce Validation.SpinningBarsLeadingFacesDissolveFirst
  PROPERTIES COST 45)

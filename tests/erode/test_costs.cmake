# The longest tests of strata_erode_tests, with their wall seconds (session 15, ctest on the
# idle 2-core machine: only their order matters), so that ctest starts them first
# (strata_test_costs): the README demo as a test is the last but 26 in test order.
set_tests_properties(Erode.CoastalArchFormsAnArchAndTheWeakLayerRecedesMost PROPERTIES COST 144)
set_tests_properties(LooseRock.TheStacksTopFallsAsOneBodyAndLiesWhereItLanded PROPERTIES COST 26)
set_tests_properties(Erode.EveryBuiltinPresetRuns PROPERTIES COST 20)

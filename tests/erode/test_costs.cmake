# The longest tests of strata_erode_tests, with their wall seconds on an idle 2-core machine
# (approximate: only their order matters), so that ctest starts them first (strata_test_costs):
# the README demo as a test runs 6 minutes and is the last but 26 in test order.
set_tests_properties(Erode.CoastalArchFormsAnArchAndTheWeakLayerRecedesMost PROPERTIES COST 362)

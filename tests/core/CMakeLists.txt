add_executable(strata_core_tests kernels_test.cpp neighbour_test.cpp determinism_test.cpp
  forces_and_stability_test.cpp
  validation_test.cpp surface_model_test.cpp rock_components_test.cpp
  body_coupling_test.cpp)
target_include_directories(strata_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_core_tests PRIVATE strata_validation strata_scene strata_core
  strata_coupling GTest::gtest_main)
strata_discover_tests(strata_core_tests TIMEOUT 900)

# The dissolution validations at CI size. One ctest entry for the whole binary: its scenes share
# their simulation runs within the process (the shapes sweep feeds calibrate, sampling,
# resolution and timestep), which per-test processes would repeat.
add_executable(strata_dissolution_tests dissolution_validation_test.cpp)
target_include_directories(strata_dissolution_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_dissolution_tests PRIVATE strata_validation strata_scene strata_core
  GTest::gtest_main)
add_test(NAME strata_dissolution_tests COMMAND strata_dissolution_tests)
# Passive OpenMP waiting as strata_discover_tests gives the others; the cost (measured wall
# seconds) starts it first.
set_tests_properties(strata_dissolution_tests PROPERTIES TIMEOUT 1800 COST 386
  ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# The hard cases of issue 6 at CI size (violent waves, impact, degenerate strata, UTM, awkward
# terrain, a 100k-step run, the CFL edge): one process per case.
add_executable(strata_hard_case_tests hard_cases_test.cpp)
target_include_directories(strata_hard_case_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_hard_case_tests PRIVATE strata_validation strata_scene strata_core
  GTest::gtest_main)
strata_discover_tests(strata_hard_case_tests TIMEOUT 600)

# After every discovery above: the costs name tests of both gtest binaries.
strata_test_costs(test_costs.cmake)

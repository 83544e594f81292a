# Parameter table and preset I/O tests: table coverage, every built-in preset, overrides, errors.
add_executable(strata_params_tests param_table_test.cpp preset_io_test.cpp)
target_link_libraries(strata_params_tests PRIVATE strata_params strata_test_support GTest::gtest_main)
target_compile_definitions(strata_params_tests PRIVATE
  STRATA_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets")
strata_discover_tests(strata_params_tests)

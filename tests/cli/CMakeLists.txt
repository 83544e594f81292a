# Command-line tests: run the built strata executable, check exit codes and output.
# The progress text is the executable's own (src/cli): compiled in for its unit test.
set(STRATA_CLI_TEST_SOURCES cli_test.cpp progress_text_test.cpp
  ${PROJECT_SOURCE_DIR}/src/cli/progress_bar.cpp)
if(NOT STRATA_CORE_ONLY)
  list(APPEND STRATA_CLI_TEST_SOURCES info_test.cpp erode_cli_test.cpp checkpoint_cli_test.cpp
    resource_limits_test.cpp)
endif()
add_executable(strata_cli_tests ${STRATA_CLI_TEST_SOURCES})
target_include_directories(strata_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(strata_cli_tests PRIVATE
  STRATA_EXE="$<TARGET_FILE:strata>"
  STRATA_TERRAINS_DIR="${PROJECT_SOURCE_DIR}/terrains")
add_dependencies(strata_cli_tests strata)
# The strata processes the tests start inherit the passive OpenMP wait.
strata_discover_tests(strata_cli_tests)

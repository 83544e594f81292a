# Test support shared by the test binaries (a temporary directory), and the tests of
# src/common (the atomic writer), which build in the core-only tree too.
add_library(strata_test_support STATIC temp_dir.cpp)
target_include_directories(strata_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_test_support PUBLIC GTest::gtest)

add_executable(strata_common_tests atomic_file_test.cpp)
target_link_libraries(strata_common_tests PRIVATE strata_common strata_test_support
  GTest::gtest_main)
strata_discover_tests(strata_common_tests)

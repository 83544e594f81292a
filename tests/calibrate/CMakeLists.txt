# Tests of src/calibrate: ensemble statistics on hand-made runs, the recession depth and its fit,
# the tank's realizations and the
# cache of its runs.
add_executable(strata_calibrate_tests ensemble_test.cpp recession_depth_test.cpp)
target_include_directories(strata_calibrate_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_calibrate_tests PRIVATE strata_calibrate GTest::gtest_main)
strata_discover_tests(strata_calibrate_tests TIMEOUT 900)

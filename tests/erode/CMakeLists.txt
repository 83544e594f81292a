add_executable(strata_erode_tests erode_test.cpp preset_fit_test.cpp lake_test.cpp river_test.cpp
  scale_free_test.cpp loose_rock_test.cpp)
target_include_directories(strata_erode_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_erode_tests PRIVATE strata_erode GTest::gtest_main)
target_compile_definitions(strata_erode_tests PRIVATE
  STRATA_TERRAINS_DIR="${PROJECT_SOURCE_DIR}/terrains")
strata_discover_tests(strata_erode_tests TIMEOUT 1200)
strata_test_costs(test_costs.cmake)

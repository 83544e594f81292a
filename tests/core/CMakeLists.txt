add_executable(strata_core_tests kernels_test.cpp neighbour_test.cpp determinism_test.cpp
  forces_and_stability_test.cpp
  validation_test.cpp)
target_include_directories(strata_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_core_tests PRIVATE strata_validation strata_scene strata_core
  GTest::gtest_main)
gtest_discover_tests(strata_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Heightfield I/O tests; inputs are made with GDAL in a temporary directory, plus terrains/.
add_executable(strata_terrain_tests
  raw_heightfield_test.cpp
  gdal_read_test.cpp
  gdal_write_test.cpp
  test_rasters.cpp)
target_link_libraries(strata_terrain_tests PRIVATE strata_terrain strata_test_support
  GTest::gtest_main)
target_compile_definitions(strata_terrain_tests PRIVATE
  STRATA_TERRAINS_DIR="${PROJECT_SOURCE_DIR}/terrains"
  STRATA_GDAL_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/gdal")
strata_discover_tests(strata_terrain_tests)

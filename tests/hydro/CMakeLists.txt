# Hydrology tests: synthetic fields in every build; the sample DEMs (terrains/) through GDAL in the
# full build only (skipped where the files are missing).
set(STRATA_HYDRO_TEST_SOURCES hydro_test_fields.cpp radix_heap_test.cpp still_water_test.cpp
  priority_flood_test.cpp flow_routing_test.cpp river_network_test.cpp basins_test.cpp)
if(NOT STRATA_CORE_ONLY)
  list(APPEND STRATA_HYDRO_TEST_SOURCES real_dem_test.cpp)
endif()
add_executable(strata_hydro_tests ${STRATA_HYDRO_TEST_SOURCES})
target_include_directories(strata_hydro_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_hydro_tests PRIVATE strata_hydro GTest::gtest_main)
if(NOT STRATA_CORE_ONLY)
  target_link_libraries(strata_hydro_tests PRIVATE strata_terrain)
  target_compile_definitions(strata_hydro_tests PRIVATE
    STRATA_TERRAINS_DIR="${PROJECT_SOURCE_DIR}/terrains")
endif()
strata_discover_tests(strata_hydro_tests)

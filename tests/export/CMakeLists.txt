# Export tests: topology and the eroded heightmap always, the OpenVDB export only in the full
# build.
set(STRATA_EXPORT_TEST_SOURCES topology_test.cpp eroded_heightfield_test.cpp)
if(NOT STRATA_CORE_ONLY)
  list(APPEND STRATA_EXPORT_TEST_SOURCES vdb_solid_test.cpp)
endif()
add_executable(strata_export_tests ${STRATA_EXPORT_TEST_SOURCES})
target_link_libraries(strata_export_tests PRIVATE strata_topology strata_eroded GTest::gtest_main)
if(NOT STRATA_CORE_ONLY)
  target_link_libraries(strata_export_tests PRIVATE strata_vdb)
endif()
strata_discover_tests(strata_export_tests)

# Export: solid topology (always built) and the OpenVDB level-set export (full build only).
add_library(strata_topology STATIC occupancy_grid.cpp solid_topology.cpp)
target_include_directories(strata_topology PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_topology PRIVATE strata_common)

if(NOT STRATA_CORE_ONLY)
  add_library(strata_vdb STATIC vdb_solid.cpp)
  target_include_directories(strata_vdb PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(strata_vdb PUBLIC OpenVDB::openvdb strata_topology PRIVATE strata_common)
endif()

# The eroded surface: final particles back into rock columns and a voxel solid (no GDAL).
add_library(strata_eroded STATIC eroded_surface.cpp)
target_include_directories(strata_eroded PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_eroded PUBLIC strata_scene strata_topology)

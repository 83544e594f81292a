# Heightfield I/O: strata_terrain_raw (no GDAL, every build) and strata_terrain (GDAL).
add_library(strata_terrain_raw STATIC raw_heightfield.cpp)
target_include_directories(strata_terrain_raw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_terrain_raw PUBLIC strata_common)

if(NOT STRATA_CORE_ONLY)
  add_library(strata_terrain STATIC gdal_heightfield.cpp heightfield_info.cpp)
  target_include_directories(strata_terrain PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(strata_terrain PUBLIC strata_terrain_raw GDAL::GDAL)
endif()

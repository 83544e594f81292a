# Scenes: particle sampling of boxes, walls, strata and terrains (no GDAL).
add_library(strata_scene lattice.cpp)
target_include_directories(strata_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_scene PUBLIC strata_core)

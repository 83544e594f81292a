# strata_common: what every host library may link (no GDAL, OpenVDB or OSMesa), e.g. the
# atomic file writer shared by the terrain, render, export and validation outputs.
add_library(strata_common STATIC atomic_file.cpp)
target_include_directories(strata_common PUBLIC ${PROJECT_SOURCE_DIR})

# strata_common: what every host library may link (no GDAL, OpenVDB or OSMesa), e.g. the
# atomic file writer shared by the terrain, render, export and validation outputs, and the
# number formatter of their tables and messages.
add_library(strata_common STATIC atomic_file.cpp format_number.cpp interrupt.cpp checksum.cpp)
target_include_directories(strata_common PUBLIC ${PROJECT_SOURCE_DIR})

# strata_common: what every host library may link (no GDAL, OpenVDB or OSMesa), e.g. the
# atomic file writer shared by the terrain, render, export and validation outputs, and the
# number formatter of their tables and messages.
add_library(strata_common STATIC atomic_file.cpp csv_file.cpp format_number.cpp interrupt.cpp
  checksum.cpp)
target_include_directories(strata_common PUBLIC ${PROJECT_SOURCE_DIR})

# strata_version: this build's version stamp (version.h), generated at every build by
# version_stamp.cmake; only the stamp's own source recompiles when the commit changes.
find_package(Git QUIET)
set(STRATA_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(strata_version_stamp
  COMMAND ${CMAKE_COMMAND} -DGIT_EXECUTABLE=${GIT_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DPROJECT_VERSION=${PROJECT_VERSION} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in
          -DOUTPUT=${STRATA_VERSION_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/version_stamp.cmake
  BYPRODUCTS ${STRATA_VERSION_CPP}
  COMMENT "Stamping the build with its git commit"
  VERBATIM)
add_library(strata_version STATIC ${STRATA_VERSION_CPP})
target_include_directories(strata_version PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(strata_version strata_version_stamp)

# Tests mirror the source tree. GPU-only tests skip with a message where no GPU answers.
include(GoogleTest)
add_subdirectory(core)
add_subdirectory(export)
if(NOT STRATA_CORE_ONLY)
  add_subdirectory(terrain)
  add_subdirectory(render)
endif()

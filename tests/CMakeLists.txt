# Tests mirror the source tree. GPU-only tests skip with a message where no GPU answers.
include(GoogleTest)
add_subdirectory(common)
add_subdirectory(core)
add_subdirectory(calibrate)     # the stirred tank's ensembles and run cache
add_subdirectory(export)
add_subdirectory(scene)
add_subdirectory(params)
add_subdirectory(cli)
add_subdirectory(hydro)
add_subdirectory(rigid)
add_subdirectory(checkpoint)    # checkpoint format and bit-identical resume of the core
add_subdirectory(fuzz)          # replay of the fuzz corpus; libFuzzer targets with STRATA_FUZZ
if(NOT STRATA_CORE_ONLY)
  add_subdirectory(terrain)
  add_subdirectory(render)
  add_subdirectory(erode)
endif()

# Host code: terrain, strata, scenes, validations, export and the command line.
add_subdirectory(export)        # topology always; OpenVDB output only in the full build
add_subdirectory(validation)
if(NOT STRATA_CORE_ONLY)
  add_subdirectory(terrain)
endif()
add_subdirectory(cli)

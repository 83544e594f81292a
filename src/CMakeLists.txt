# Host code: terrain, strata, scenes, validations, export and the command line.
add_subdirectory(export)        # topology always; OpenVDB output only in the full build
add_subdirectory(scene)
add_subdirectory(validation)
add_subdirectory(terrain)       # raw .r16/.r32 always; GDAL only in the full build
add_subdirectory(cli)

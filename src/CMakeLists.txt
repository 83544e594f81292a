# Host code: terrain, strata, scenes, validations, export and the command line.
add_subdirectory(common)        # the atomic writer and other dependency-free utilities
add_subdirectory(export)        # topology always; OpenVDB output only in the full build
add_subdirectory(rigid)         # rigid bodies on the host (Eigen)
add_subdirectory(scene)
add_subdirectory(calibrate)     # `strata calibrate`: the stirred tank, its ensembles, Eq. 7's fit
add_subdirectory(validation)
add_subdirectory(terrain)       # raw .r16/.r32 always; GDAL only in the full build
add_subdirectory(hydro)         # still water, depression filling, D8 routing, rivers (no GDAL)
add_subdirectory(params)        # parameter table, presets (embedded presets/*.toml)
add_subdirectory(checkpoint)    # simulation state files for --checkpoint / --resume
add_subdirectory(erode)         # the erode job as a library
add_subdirectory(cli)

# The strata executable: a thin main over the libraries.
add_executable(strata main.cpp command_validate.cpp command_presets.cpp command_erode.cpp
  progress_bar.cpp command_calibrate.cpp)
target_include_directories(strata PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata PRIVATE strata_calibrate strata_validation strata_erode strata_params strata_version
  CLI11::CLI11)
# The build's commands beyond the core: exactly one of the two (see AddBuildCommands).
if(STRATA_CORE_ONLY)
  target_sources(strata PRIVATE commands_core.cpp)
else()
  target_sources(strata PRIVATE commands_full.cpp command_info.cpp command_render.cpp)
  target_link_libraries(strata PRIVATE strata_terrain strata_render)
endif()
set_target_properties(strata PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Validation scenes (physics against physics), shared by `strata validate` and the tests. The
# scenes a file can describe are scenes/*.toml, embedded like the presets.
include(${PROJECT_SOURCE_DIR}/src/params/EmbedToml.cmake)
strata_embed_toml(STRATA_VALIDATION_SCENES_CPP ${CMAKE_CURRENT_SOURCE_DIR}/scenes
                  EmbeddedValidationScenes)

add_library(strata_validation validation.cpp validation_scenes.cpp ${STRATA_VALIDATION_SCENES_CPP}
  hydrostatic.cpp dam_break.cpp dissolution_checks.cpp shapes.cpp sampling.cpp resolution.cpp timestep.cpp
  layers.cpp hard_cases_common.cpp hard_waves.cpp hard_impact.cpp hard_strata.cpp hard_utm.cpp
  hard_terrain.cpp hard_long_run.cpp hard_cfl_edge.cpp still_tank_scene.cpp rigid_fall.cpp
  body_tank_scene.cpp buoyancy.cpp spinning.cpp)
target_include_directories(strata_validation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_validation PUBLIC strata_calibrate strata_eroded strata_scene
  strata_core PRIVATE strata_common strata_rigid strata_coupling strata_params)

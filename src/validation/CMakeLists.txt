# Validation scenes (physics against physics), shared by `strata validate` and the tests.
add_library(strata_validation validation.cpp hydrostatic.cpp dam_break.cpp
  dissolution_scene.cpp calibration.cpp shapes.cpp sampling.cpp resolution.cpp timestep.cpp
  layers.cpp)
target_include_directories(strata_validation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_validation PUBLIC strata_scene strata_core)

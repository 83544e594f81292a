# Scenes: lattice sampling, built-in terrains, strata and water into particles (no GDAL).
add_library(strata_scene lattice.cpp hydrostatic_start.cpp terrain_generators.cpp scene_builder.cpp height_closure.cpp
  terrain_profile.cpp scene_plan.cpp still_water_columns.cpp river_corridor.cpp
  ../strata/strata_model.cpp)
target_include_directories(strata_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_scene PUBLIC strata_core strata_hydro strata_common strata_params)

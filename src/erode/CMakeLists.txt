# The erode job as a library (the CLI and the tests call RunErode).
add_library(strata_erode STATIC erode_run.cpp erode_plan.cpp preset_fit.cpp lake.cpp river.cpp detached_rock.cpp
  erode_checkpoint.cpp loose_rock.cpp raw_terrain.cpp)
target_include_directories(strata_erode PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_erode PUBLIC strata_eroded strata_scene strata_params
  strata_terrain_raw strata_topology strata_checkpoint strata_coupling)
# The build's reader and writers: exactly one of the two (see erode_io.h).
if(STRATA_CORE_ONLY)
  target_sources(strata_erode PRIVATE erode_io_core.cpp)
else()
  target_sources(strata_erode PRIVATE erode_io_full.cpp erode_renders.cpp)
  target_link_libraries(strata_erode PUBLIC strata_terrain strata_vdb strata_render)
endif()

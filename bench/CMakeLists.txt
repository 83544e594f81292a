# Benchmarks (not tests): print figures with the device that produced them.
add_executable(strata_bench sph_bench.cpp)
target_include_directories(strata_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_bench PRIVATE strata_scene strata_core CLI11::CLI11)
set_target_properties(strata_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Speed against error (issue 6): reference scenes over spacing, CFL and solver. Builds in the
# core-only tree too (strata_erode leaves GDAL, OpenVDB and OSMesa out there).
add_executable(strata_sweep sweep.cpp)
target_include_directories(strata_sweep PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_sweep PRIVATE strata_erode strata_validation strata_params
  strata_scene strata_core strata_common CLI11::CLI11)
target_compile_definitions(strata_sweep PRIVATE
  STRATA_SWEEP_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/sweep_plot.gp")
set_target_properties(strata_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Hydrology steps (issue 15) on the shared real DEMs (full build) and a synthetic 4096^2 terrain.
add_executable(strata_hydrology_bench hydrology_bench.cpp)
target_include_directories(strata_hydrology_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_hydrology_bench PRIVATE strata_hydro CLI11::CLI11)
target_compile_definitions(strata_hydrology_bench PRIVATE
  STRATA_TERRAINS_DIR="${PROJECT_SOURCE_DIR}/terrains")
if(NOT STRATA_CORE_ONLY)
  target_link_libraries(strata_hydrology_bench PRIVATE strata_terrain)
  target_compile_definitions(strata_hydrology_bench PRIVATE STRATA_HYDRO_BENCH_GDAL)
endif()
set_target_properties(strata_hydrology_bench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The rock's connected components (issue 16): labelling time on about 1M rock particles.
add_executable(strata_components_bench components_bench.cpp)
target_include_directories(strata_components_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_components_bench PRIVATE strata_scene strata_core CLI11::CLI11)
set_target_properties(strata_components_bench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The buoyancy validation's lift (issue 16): a box held still in its tank, its lift against
# rho0 g V_sub, by part and under exact hydrostatics.
add_executable(strata_buoyancy_probe buoyancy_probe.cpp)
target_include_directories(strata_buoyancy_probe PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_buoyancy_probe PRIVATE strata_validation strata_scene strata_core
  CLI11::CLI11)
set_target_properties(strata_buoyancy_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The heavy cube's rest on the tank's floor (issue 16): what it rests on.
add_executable(strata_cube_film_probe cube_film_probe.cpp)
target_include_directories(strata_cube_film_probe PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_cube_film_probe PRIVATE strata_validation strata_coupling strata_scene
  strata_core CLI11::CLI11)
set_target_properties(strata_cube_film_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The area law's geometry (issue 13): time to a dissolved fraction against the depth a face
# receding at one speed must reach, per shape of the rotating tank.
add_executable(strata_recession_probe recession_probe.cpp)
target_include_directories(strata_recession_probe PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_recession_probe PRIVATE strata_calibrate strata_core CLI11::CLI11)
set_target_properties(strata_recession_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

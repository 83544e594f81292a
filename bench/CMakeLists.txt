# Benchmarks (not tests): print figures with the device that produced them.
add_executable(strata_bench sph_bench.cpp)
target_include_directories(strata_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_bench PRIVATE strata_scene strata_core CLI11::CLI11)
set_target_properties(strata_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

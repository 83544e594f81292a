# The shared particle core: one source, compiled for the CPU (OpenMP) and, with nvcc, for CUDA.
add_library(strata_core
  platform.cpp
  memory.cpp
  simulation.cpp
  engine_cpu.cpp
  rock_components.cpp)
target_include_directories(strata_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_core PUBLIC OpenMP::OpenMP_CXX)
if(STRATA_WITH_CUDA)
  target_sources(strata_core PRIVATE cuda_runtime.cpp engine_cuda.cu)
  target_link_libraries(strata_core PUBLIC CUDA::cudart)
  # No --use_fast_math: CPU and GPU must compute the same functions.
  target_compile_options(strata_core PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr -lineinfo -Xcompiler=-Wall,-Wextra>)
  target_compile_definitions(strata_core PUBLIC STRATA_WITH_CUDA=1)
else()
  target_sources(strata_core PRIVATE cuda_runtime_absent.cpp)
endif()

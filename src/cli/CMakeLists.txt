# The strata executable: a thin main over the libraries.
add_executable(strata main.cpp command_validate.cpp)
target_include_directories(strata PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata PRIVATE strata_validation CLI11::CLI11)
if(STRATA_CORE_ONLY)
  target_compile_definitions(strata PRIVATE STRATA_CORE_ONLY=1)
endif()
set_target_properties(strata PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

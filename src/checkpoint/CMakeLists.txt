# Checkpoints: a simulation's state in a versioned, checksummed file (core-only builds too).
add_library(strata_checkpoint STATIC checkpoint_file.cpp)
target_include_directories(strata_checkpoint PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_checkpoint PUBLIC strata_core strata_common strata_version)

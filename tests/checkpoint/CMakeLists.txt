# Checkpoints of the core and their file format (core-only builds too); the kill-and-resume
# test of `strata erode` is in tests/cli (it needs the full build's outputs).
add_executable(strata_checkpoint_tests checkpoint_test.cpp)
target_include_directories(strata_checkpoint_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_checkpoint_tests PRIVATE strata_checkpoint strata_scene strata_core
  GTest::gtest_main)
strata_discover_tests(strata_checkpoint_tests TIMEOUT 600)

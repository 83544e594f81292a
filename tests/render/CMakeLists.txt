# strata_render_tests: headless GL, PNG IO, image diffs, meshes and golden-image renders.
add_executable(strata_render_tests
  frame_writer_test.cpp
  golden.cpp
  golden_test.cpp
  headless_test.cpp
  image_diff_test.cpp
  mesh_test.cpp
  png_io_test.cpp
  scale_bar_test.cpp
  test_scenes.cpp)
target_link_libraries(strata_render_tests PRIVATE strata_render GTest::gtest_main)
target_compile_definitions(strata_render_tests PRIVATE
  STRATA_RENDER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  STRATA_RENDER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRATA_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")
strata_discover_tests(strata_render_tests PREFIX "render.")

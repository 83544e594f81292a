# strata_render: off-screen OSMesa renders of heightfields and VDB solids, PNG IO, image diffs.
add_library(strata_render STATIC
  camera.cpp
  color_volume.cpp
  colormap.cpp
  draw.cpp
  font.cpp
  frame_writer.cpp
  heightfield_mesh.cpp
  image.cpp
  image_diff.cpp
  mesh.cpp
  osmesa_context.cpp
  png_io.cpp
  scale_bar.cpp
  vdb_mesh.cpp
  views.cpp)
target_include_directories(strata_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(strata_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(strata_render PUBLIC OpenVDB::openvdb PRIVATE strata_common ${OSMESA_LIBRARY}
  PNG::PNG)

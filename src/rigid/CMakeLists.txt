# Rigid bodies on the host (Eigen): mass properties, the integrator, forces, ground contact.
add_library(strata_rigid STATIC mass_properties.cpp rigid_body.cpp wrench.cpp integrator.cpp
  contact_surface.cpp contact.cpp rigid_world.cpp)
target_include_directories(strata_rigid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_rigid PUBLIC Eigen3::Eigen PRIVATE strata_common)

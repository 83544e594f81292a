# Rigid bodies on the host (Eigen): mass properties, the integrator, forces, ground contact.
add_library(strata_rigid STATIC mass_properties.cpp rigid_body.cpp wrench.cpp integrator.cpp
  contact_surface.cpp contact.cpp body_contact.cpp rigid_world.cpp voxel_ground.cpp body_islands.cpp)
target_include_directories(strata_rigid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_rigid PUBLIC Eigen3::Eigen PRIVATE strata_common OpenMP::OpenMP_CXX)
# The bodies in the SPH water: loads from the particle core, poses back to it.
add_library(strata_coupling STATIC fluid_coupling.cpp)
target_include_directories(strata_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_coupling PUBLIC strata_rigid strata_core PRIVATE strata_common)

# `strata calibrate`: the stirred tank, ensembles of its runs and the fit of the paper's Eq. 7
# (a product feature; the physics checks built on the same tank are in src/validation).
add_library(strata_calibrate STATIC stirred_tank.cpp ensemble.cpp calibration.cpp
  recession_depth.cpp)
target_include_directories(strata_calibrate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_calibrate PUBLIC strata_core PRIVATE strata_scene strata_common)

# Hydrology of heightfields: still water, Priority-Flood depression filling, D8 routing and
# rivers. No GDAL, so the core-only build has it too. Hand-written: Debian 12 packages no
# library for it (RichDEM, WhiteboxTools and TauDEM are not packaged; GDAL has no depression
# filling or flow routing; GRASS and SAGA are GIS applications, not libraries for a grid).
add_library(strata_hydro STATIC d8.cpp still_water.cpp priority_flood.cpp flow_routing.cpp basins.cpp
  river_network.cpp)
target_include_directories(strata_hydro PUBLIC ${PROJECT_SOURCE_DIR})

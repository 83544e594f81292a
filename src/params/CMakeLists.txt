# Parameter table and preset I/O; presets/*.toml are embedded into the library at build time.
include(${CMAKE_CURRENT_SOURCE_DIR}/EmbedToml.cmake)
strata_embed_toml(STRATA_BUILTIN_PRESETS_CPP ${PROJECT_SOURCE_DIR}/presets EmbeddedPresets)

add_library(strata_params STATIC param_table.cpp preset_io.cpp ${STRATA_BUILTIN_PRESETS_CPP})
target_include_directories(strata_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_params PUBLIC strata_tomlpp)

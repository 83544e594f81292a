# Parameter table and preset I/O; presets/*.toml are embedded into the library at build time.
file(GLOB STRATA_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/presets/*.toml)
string(REPLACE ";" "," STRATA_PRESET_LIST "${STRATA_PRESET_FILES}")
set(STRATA_BUILTIN_PRESETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_presets.cpp)
add_custom_command(
  OUTPUT ${STRATA_BUILTIN_PRESETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DPRESET_FILES=${STRATA_PRESET_LIST}
          -DOUTPUT=${STRATA_BUILTIN_PRESETS_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake
  DEPENDS ${STRATA_PRESET_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake
  COMMENT "Embedding presets/*.toml"
  VERBATIM)

add_library(strata_params STATIC param_table.cpp preset_io.cpp ${STRATA_BUILTIN_PRESETS_CPP})
target_include_directories(strata_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_params PUBLIC strata_tomlpp)

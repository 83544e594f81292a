# strata_embed_toml(OUT_VAR DIR FUNCTION): a C++ source, generated at build time by
# embed_presets.cmake, embedding every DIR/*.toml as a raw string and returning them from
# `std::span<const EmbeddedPreset> FUNCTION()` (builtin_presets.h); its path goes to OUT_VAR.
function(strata_embed_toml out_var dir function)
  file(GLOB files CONFIGURE_DEPENDS ${dir}/*.toml)
  string(REPLACE ";" "," list "${files}")
  set(script ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_presets.cmake)
  set(cpp ${CMAKE_CURRENT_BINARY_DIR}/${function}.cpp)
  add_custom_command(
    OUTPUT ${cpp}
    COMMAND ${CMAKE_COMMAND} -DPRESET_FILES=${list} -DOUTPUT=${cpp} -DFUNCTION=${function}
            -P ${script}
    DEPENDS ${files} ${script}
    COMMENT "Embedding ${dir}/*.toml"
    VERBATIM)
  set(${out_var} ${cpp} PARENT_SCOPE)
endfunction()

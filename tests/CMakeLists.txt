# Tests mirror the source tree. GPU-only tests skip with a message where no GPU answers.
include(GoogleTest)
add_subdirectory(common)
add_subdirectory(core)
add_subdirectory(calibrate)     # the stirred tank's ensembles and run cache
add_subdirectory(export)
add_subdirectory(scene)
add_subdirectory(params)
add_subdirectory(cli)
add_subdirectory(hydro)
add_subdirectory(rigid)
add_subdirectory(checkpoint)    # checkpoint format and bit-identical resume of the core
add_subdirectory(fuzz)          # replay of the fuzz corpus; libFuzzer targets with STRATA_FUZZ
if(NOT STRATA_CORE_ONLY)
  add_subdirectory(terrain)
  add_subdirectory(render)
  add_subdirectory(erode)
endif()

# The house rule of issue 17: no function in src/ over 80 lines, from the signature to the
# closing brace (scripts/function_lengths.py, a brace scanner; its self-test checks it on code
# whose lengths are known, with braces in comments, literals and initializers).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME function_lengths_self_test
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --self-test)
  add_test(NAME function_lengths
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --max 80
      ${PROJECT_SOURCE_DIR}/src)
endif()

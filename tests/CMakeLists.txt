# Tests mirror the source tree. GPU-only tests skip with a message where no GPU answers.
include(GoogleTest)

# strata_discover_tests(TARGET [TIMEOUT s] [PREFIX p]): the target's tests, one ctest entry
# each, all with OpenMP's passive wait. ctest runs two tests at a time on CI's 2 cores, each
# with 2 OpenMP threads, and threads spinning at a barrier take the slices the working ones need
# (the dissolution validations took 1.8x longer with the default active wait, the 5-point kill
# test 344 s instead of ~30; the results are the same bits: no reduction depends on timing).
function(strata_discover_tests target)
  cmake_parse_arguments(ARG "" "TIMEOUT;PREFIX" "" ${ARGN})
  set(properties ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  if(ARG_TIMEOUT)
    list(APPEND properties TIMEOUT ${ARG_TIMEOUT})
  endif()
  set(prefix)
  if(ARG_PREFIX)
    set(prefix TEST_PREFIX ${ARG_PREFIX})
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 ${prefix} PROPERTIES ${properties})
endfunction()

# strata_test_costs(FILE): the measured wall seconds of a directory's longest tests, as COST
# properties (FILE sets them once its tests exist), so that ctest starts them first: on a clean
# clone there is no cost history, and a 6-minute test started last leaves one core idle.
function(strata_test_costs file)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/${file})
endfunction()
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

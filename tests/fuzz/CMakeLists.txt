# Fuzzing (issue 18): the entry points of fuzz_entries.h, a replay test of the seed corpus and
# the kept regressions (every build), and with STRATA_FUZZ=ON (clang) one libFuzzer binary per
# target: fuzz_preset, fuzz_override, fuzz_raw, fuzz_checkpoint, fuzz_gdal (scripts/fuzz.sh runs
# them). Only fuzz_gdal links GDAL.
add_library(strata_fuzz_params STATIC preset_fuzz.cpp override_fuzz.cpp)
target_include_directories(strata_fuzz_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_fuzz_params PUBLIC strata_params)
add_library(strata_fuzz_raw STATIC raw_fuzz.cpp)
target_include_directories(strata_fuzz_raw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_fuzz_raw PUBLIC strata_terrain_raw)
add_library(strata_fuzz_checkpoint STATIC checkpoint_fuzz.cpp)
target_include_directories(strata_fuzz_checkpoint PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(strata_fuzz_checkpoint PUBLIC strata_checkpoint)
set(STRATA_FUZZ_TARGETS preset:FuzzPreset:params override:FuzzOverride:params raw:FuzzRaw:raw
  checkpoint:FuzzCheckpoint:checkpoint)
if(NOT STRATA_CORE_ONLY)
  add_library(strata_fuzz_gdal STATIC gdal_fuzz.cpp)
  target_include_directories(strata_fuzz_gdal PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(strata_fuzz_gdal PUBLIC strata_terrain)
  list(APPEND STRATA_FUZZ_TARGETS gdal:FuzzGdal:gdal)
endif()

add_executable(strata_fuzz_replay_tests fuzz_replay_test.cpp)
target_link_libraries(strata_fuzz_replay_tests PRIVATE strata_fuzz_params strata_fuzz_raw
  strata_fuzz_checkpoint
  $<$<NOT:$<BOOL:${STRATA_CORE_ONLY}>>:strata_fuzz_gdal> GTest::gtest_main)
target_compile_definitions(strata_fuzz_replay_tests PRIVATE
  STRATA_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}" $<$<NOT:$<BOOL:${STRATA_CORE_ONLY}>>:STRATA_FUZZ_GDAL>)
strata_discover_tests(strata_fuzz_replay_tests)

if(STRATA_FUZZ)
  foreach(target ${STRATA_FUZZ_TARGETS})
    string(REPLACE ":" ";" target ${target})
    list(GET target 0 name)
    list(GET target 1 entry)
    list(GET target 2 library)
    add_executable(fuzz_${name} libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE STRATA_FUZZ_ENTRY=strata::fuzz::${entry})
    target_link_libraries(fuzz_${name} PRIVATE strata_fuzz_${library})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

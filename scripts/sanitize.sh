#!/usr/bin/env bash
# Builds the CPU unit tests that need neither OpenGL nor long SPH runs with AddressSanitizer +
# UndefinedBehaviorSanitizer (clang) in build-fuzz/, the fuzz targets' tree, and runs them: the
# atomic writer, the parameter table and presets, the raw and GDAL heightfield readers and
# writers, checkpoints (with short CPU engine runs), scene building and the hydrostatic start,
# hydrology, rigid bodies and the fuzz corpus replay. Any finding (memory error, leak, UB) fails
# the test that met it and this script exits non-zero. `.ci/run` runs it (README's test
# command); left out: the SPH validations and hard cases (minutes each under ASan), export
# (OpenVDB's templates under ASan would double the tree's compile time) and the CLI.
#   scripts/sanitize.sh [GTEST_FILTER]
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-*}
tests=(strata_common_tests strata_params_tests strata_terrain_tests strata_checkpoint_tests
  strata_scene_tests strata_hydro_tests strata_rigid_tests strata_fuzz_replay_tests)

source scripts/sanitizer_tree.sh
configure_sanitizer_tree
cmake --build build-fuzz --parallel "$(nproc)" --target "${tests[@]}"

export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1
export OMP_WAIT_POLICY=PASSIVE
status=0
for t in "${tests[@]}"; do
  binary=$(find build-fuzz/tests -name "$t" -type f -perm -u+x | head -1)
  start=$SECONDS
  if "$binary" --gtest_filter="$filter" --gtest_brief=1 >"build-fuzz/$t.log" 2>&1; then
    echo "sanitize $t: $(grep -m1 -oE '[0-9]+ tests? from [0-9]+ test suites? ran' "build-fuzz/$t.log" ||
      echo passed) ($((SECONDS - start)) s), no finding"
  else
    status=1
    echo "sanitize $t: FAILED ($((SECONDS - start)) s, log build-fuzz/$t.log):" >&2
    grep -E -B2 -A25 '^==[0-9]+==ERROR|runtime error|\[  FAILED  \]' "build-fuzz/$t.log" |
      head -80 >&2
  fi
done
exit "$status"

#!/usr/bin/env bash
# Builds a fast CPU subset of the unit tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (g++, STRATA_SANITIZE=ON, no CUDA) in build-asan/ and runs it: the parameter table and presets,
# the atomic writer, the raw and GDAL heightfield readers and writers, scene building, hydrology
# and the fuzz corpus replay. Any finding (memory error, leak, UB) fails the test that met it,
# and this script exits non-zero. Left out: the SPH core's tests (minutes each under ASan) and
# the export tests (OpenVDB's templates under ASan are 40% of this build's compile time; they
# passed clean when last tried, issue 18).
#   scripts/sanitize.sh [GTEST_FILTER]
set -euo pipefail
cd "$(dirname "$0")/.."
filter=${1:-*}
tests=(strata_common_tests strata_params_tests strata_terrain_tests strata_scene_tests
  strata_hydro_tests strata_fuzz_replay_tests)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTRATA_SANITIZE=ON \
  -DSTRATA_CUDA=OFF "${launcher[@]}" >build-asan.configure.log ||
  { cat build-asan.configure.log; exit 1; }
rm -f build-asan.configure.log
cmake --build build-asan --parallel "$(nproc)" --target "${tests[@]}"

export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1
export OMP_WAIT_POLICY=PASSIVE
status=0
for t in "${tests[@]}"; do
  binary=$(find build-asan/tests -name "$t" -type f -perm -u+x | head -1)
  start=$SECONDS
  if "$binary" --gtest_filter="$filter" --gtest_brief=1 >"build-asan/$t.log" 2>&1; then
    echo "sanitize $t: passed ($((SECONDS - start)) s)"
  else
    status=1
    echo "sanitize $t: FAILED ($((SECONDS - start)) s, log build-asan/$t.log):" >&2
    grep -E -B2 -A25 '^==[0-9]+==ERROR|runtime error|\[  FAILED  \]' "build-asan/$t.log" |
      head -80 >&2
  fi
done
exit "$status"

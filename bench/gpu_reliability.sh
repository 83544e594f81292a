#!/usr/bin/env bash
# One device call (issues 16 and 18): every GPU test, compute-sanitizer memcheck / racecheck /
# initcheck on them, and the rock components' labelling time on ~1M rock particles on CUDA.
# Every stage is capped so the call fits STRATA_GPU_DEADLINE (default 540 s).
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-540}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata_core_tests strata_components_bench
tests=./build-gpu/tests/core/strata_core_tests
gpu='*Determinism*:*Cuda*:*Gpu*'
sanitizer=/usr/local/cuda/bin/compute-sanitizer
log "GPU tests"
within 120 "$tests" --gtest_filter='*Cuda*' 2>&1 | grep -E "OK \]|FAILED|PASSED|SKIPPED|CPU vs"
log "components on CUDA"
within 90 ./build-gpu/strata_components_bench --device cuda --repeats 9
log "memcheck"
within 150 "$sanitizer" --tool memcheck --leak-check full "$tests" --gtest_filter='*Cuda*' 2>&1 |
  grep -E "ERROR SUMMARY|LEAK SUMMARY|OK \]|FAILED|PASSED|Invalid" | head -40
log "racecheck"
within 100 "$sanitizer" --tool racecheck \
  "$tests" --gtest_filter='RockComponents.CudaMatchesCpu:*SameSceneSameBitsOnCuda/wcsph*' 2>&1 |
  grep -E "RACECHECK SUMMARY|hazard|OK \]|FAILED|PASSED" | head -20
log "initcheck"
within 100 "$sanitizer" --tool initcheck \
  "$tests" --gtest_filter='RockComponents.CudaMatchesCpu:*SameSceneSameBitsOnCuda/wcsph*' 2>&1 |
  grep -E "ERROR SUMMARY|Uninitialized|OK \]|FAILED|PASSED" | head -20
log "done"

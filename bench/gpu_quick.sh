#!/usr/bin/env bash
# A short device call for when little device time is left: build the core tests and the
# benchmark only, run the GPU determinism and CPU/CUDA agreement tests, and benchmark WCSPH at
# 1M and 4M particles. Every stage is capped so the call fits STRATA_GPU_DEADLINE (default 220 s).
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-220}
logs=/tmp/strata-gpu-logs
mkdir -p "$logs"
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu "$logs" strata_bench strata_core_tests
left=$((deadline - SECONDS))
timeout $((left / 2)) env STRATA_CUDA_SYNC=1 ./build-gpu/tests/core/strata_core_tests --gtest_filter='*Determinism*:*Cuda*:*Gpu*' 2>&1 |
  grep -E "OK|FAIL|CPU vs CUDA|SKIP|PASSED"
echo "tests done (t = ${SECONDS} s)"
left=$((deadline - SECONDS))
((left > 10)) && timeout "$left" ./build-gpu/strata_bench --device cuda --sizes 1000000 4000000 --steps 30
echo "done (t = ${SECONDS} s)"

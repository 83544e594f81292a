#!/usr/bin/env bash
# One device call for the convergence work: build (core-only + CUDA), the GPU tests and the
# CPU/CUDA agreement, the benchmark, coastal-arch at 0.3 / 0.2 / 0.15 m on CUDA, the dam break
# at L/d 80, and an initcheck of the DFSPH determinism test, each stage capped so the call fits
# STRATA_GPU_DEADLINE (default 560 s). Logs go to stdout; $OUT gets the dam-break series.
set -uo pipefail
out=${OUT:-/tmp/strata-gpu}
logs=/tmp/strata-gpu-logs
mkdir -p "$out" "$logs"
deadline=${STRATA_GPU_DEADLINE:-560}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu "$logs" strata strata_bench strata_core_tests
tests=./build-gpu/tests/core/strata_core_tests
log gpu tests
within 90 env STRATA_CUDA_SYNC=1 "$tests" --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*' 2>&1 |
  grep -E "OK \]|FAILED|PASSED|CPU vs CUDA|step" | head -40
log bench
within 50 ./build-gpu/strata_bench --device cuda --sizes 100000 1000000 4000000 --steps 30
for s in 0.3 0.2 0.15; do
  log "coastal-arch $s m"
  cuda_erode 100 "$logs/arch_$s" --preset coastal-arch --set sim.spacing=$s | grep -E "particles|simulated|arch|layer|  |wall|Mach"
done
log dam-break L/d 80
within 60 ./build-gpu/strata validate dam-break --device cuda --resolution 80 --csv "$out/dam_break_80.csv" | tail -8
log initcheck
if command -v compute-sanitizer >/dev/null; then
  within 90 compute-sanitizer --tool initcheck --error-exitcode 3 "$tests" \
    --gtest_filter='*SameSceneSameBitsOnCuda/dfsph*' 2>&1 | grep -E "ERROR SUMMARY|Uninitialized|OK|FAIL" | head -20
fi
log done

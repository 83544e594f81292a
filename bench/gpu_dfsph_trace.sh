#!/usr/bin/env bash
# A short device call that traces where the CPU and CUDA backends part on the determinism
# scene (both pressure solvers, lockstep), checks the GPU's reads of uninitialised memory
# (compute-sanitizer initcheck) and runs the GPU tests. Logs go to $OUT.
set -uo pipefail
out=${OUT:-/tmp/strata-gpu}
mkdir -p "$out"
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu "$out" strata_core_tests
tests=./build-gpu/tests/core/strata_core_tests
timeout 120 "$tests" --gtest_filter='*CpuAndCudaAgree*' > "$out/agree.txt" 2>&1
grep -E "step|CPU vs CUDA|OK|FAIL" "$out/agree.txt" | head -40
echo "agree done (t = ${SECONDS} s)"
if command -v compute-sanitizer >/dev/null; then
  timeout 150 compute-sanitizer --tool initcheck --error-exitcode 3 "$tests" \
    --gtest_filter='*SameSceneSameBitsOnCuda/dfsph*' > "$out/initcheck.txt" 2>&1
  grep -E "ERROR SUMMARY|Uninitialized|at .* in |OK|FAIL" "$out/initcheck.txt" | head -30
fi
echo "initcheck done (t = ${SECONDS} s)"
timeout 100 env STRATA_CUDA_SYNC=1 "$tests" --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*' > "$out/gpu_tests.txt" 2>&1
grep -E "OK \]|FAILED|PASSED" "$out/gpu_tests.txt" | head -30
echo "done (t = ${SECONDS} s)"

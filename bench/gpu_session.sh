#!/usr/bin/env bash
# One device call: build (core-only + CUDA), GPU tests, benchmark (both pressure solvers),
# validations, the finer coastal-arch, and an Nsight Compute summary of the step kernels.
# Every stage runs under a share of one overall deadline, so a slow stage cannot eat the call.
# Logs go to $OUT.
set -uo pipefail
out=${OUT:-/tmp/strata-gpu}
deadline=${STRATA_GPU_DEADLINE:-560}
bash bench/gpu_run.sh || exit 1
log() { echo "== $* (t = ${SECONDS} s)"; }
# within N CMD...: runs CMD for at most N seconds, and never past the deadline.
within() {
  local n=$1; shift
  local left=$((deadline - SECONDS))
  ((left < n)) && n=$left
  ((n <= 5)) && { echo "skipped (deadline): $*"; return 1; }
  timeout "$n" "$@"
}
log tests
within 100 ./build-gpu/tests/core/strata_core_tests --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*' 2>&1 |
  grep -E "OK|FAIL|CPU vs CUDA|SKIP" | tee "$out/gpu_tests.txt"
log bench cuda wcsph
within 90 ./build-gpu/strata_bench --device cuda --steps 50 | tee "$out/bench_cuda.txt"
log bench cuda dfsph
within 60 ./build-gpu/strata_bench --device cuda --solver dfsph --sizes 1000000 4000000 --steps 30 |
  tee -a "$out/bench_cuda.txt"
log validations
within 60 ./build-gpu/strata validate dam-break --device cuda --resolution 100 --csv "$out/dam_break_100.csv" | tail -7 | tee "$out/validate.txt"
within 50 ./build-gpu/strata validate dam-break --device cuda --solver dfsph --resolution 100 | tail -7 | tee -a "$out/validate.txt"
within 40 ./build-gpu/strata validate hydrostatic --device cuda --resolution 40 | tail -8 | tee -a "$out/validate.txt"
within 40 ./build-gpu/strata validate hydrostatic --device cuda --solver dfsph --resolution 40 | tail -8 | tee -a "$out/validate.txt"
log coastal-arch finer
within 130 /usr/bin/time -f "wall %e s" ./build-gpu/strata -q erode --preset coastal-arch --device cuda \
  --set sim.spacing=0.15 "$out/arch_0.15" 2>&1 | grep -E "particles|simulated|arch|layer|  |wall" | tee -a "$out/arch.txt"
log ncu
if command -v ncu >/dev/null; then
  within 80 ncu --launch-skip 200 --launch-count 14 --section SpeedOfLight --section MemoryWorkloadAnalysis \
    ./build-gpu/strata_bench --device cuda --sizes 1000000 --steps 20 > "$out/ncu.txt" 2>&1
  grep -E "ForEachKernel|DeviceRadix|Memory Throughput|Compute \(SM\)|Duration|L1/TEX Hit|L2 Hit|DRAM Throughput" "$out/ncu.txt" | head -120
fi
log done

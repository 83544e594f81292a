#!/usr/bin/env bash
# One device call: build (core-only + CUDA), GPU tests, benchmark, validations, the finer
# coastal-arch, and an Nsight Compute summary of the step kernels. Logs go to $OUT.
set -uo pipefail
out=${OUT:-/tmp/strata-gpu}
bash bench/gpu_run.sh || exit 1
log() { echo "== $*"; }
log tests
timeout 120 ./build-gpu/tests/core/strata_core_tests --gtest_filter='Determinism*:Neigh*:*Cuda*:*Gpu*' 2>&1 | grep -E "OK|FAIL|CPU vs CUDA|SKIP" | tee "$out/gpu_tests.txt"
log bench cuda
timeout 120 ./build-gpu/strata_bench --device cuda --steps 50 | tee "$out/bench_cuda.txt"

log coastal-arch finer
for s in 0.15; do
  timeout 150 /usr/bin/time -f "wall %e s" ./build-gpu/strata -q erode --preset coastal-arch --device cuda \
    --set sim.spacing=$s "$out/arch_$s" 2>&1 | grep -E "particles|simulated|arch|layer|  |wall" | tee -a "$out/arch.txt"
done
log validations
timeout 80 ./build-gpu/strata validate dam-break --device cuda --resolution 100 --csv "$out/dam_break_100.csv" | tail -7 | tee "$out/validate.txt"
timeout 60 ./build-gpu/strata validate hydrostatic --device cuda --resolution 40 | tail -8 | tee -a "$out/validate.txt"
log ncu
if command -v ncu >/dev/null; then
  timeout 90 ncu --launch-skip 200 --launch-count 14 --section SpeedOfLight --section MemoryWorkloadAnalysis \
    ./build-gpu/strata_bench --device cuda --sizes 1000000 --steps 20 > "$out/ncu.txt" 2>&1
  grep -E "ForEachKernel|DeviceRadix|Memory Throughput|Compute \(SM\)|Duration|L1/TEX Hit|L2 Hit|DRAM Throughput" "$out/ncu.txt" | head -120
fi

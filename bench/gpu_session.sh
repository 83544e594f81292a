#!/usr/bin/env bash
# One device call: build (core-only + CUDA), GPU tests (each kernel checked: STRATA_CUDA_SYNC),
# a compute-sanitizer memcheck of the GPU determinism test, benchmark (both pressure solvers), the
# finer coastal-arch, the dam break at L/d = 100, an Nsight Compute summary of the step kernels
# and, with the time left, the speed/error sweep. Every stage runs under a share of one overall
# deadline, so a slow stage cannot eat the call. Logs go to stdout; $OUT gets only the few files
# worth fetching (sweep CSV/Markdown, the dam-break series, the ncu report).
set -uo pipefail
out=${OUT:-/tmp/strata-gpu}
logs=/tmp/strata-gpu-logs
mkdir -p "$out" "$logs"
deadline=${STRATA_GPU_DEADLINE:-560}
OUT=$logs bash bench/gpu_run.sh || exit 1
source "$(dirname "$0")/gpu_build.sh"
log tests
within 80 env STRATA_CUDA_SYNC=1 ./build-gpu/tests/core/strata_core_tests --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*' 2>&1 |
  grep -E "OK|FAIL|CPU vs CUDA|SKIP"
log compute-sanitizer memcheck
if command -v compute-sanitizer >/dev/null; then
  within 60 compute-sanitizer --tool memcheck --error-exitcode 3 ./build-gpu/tests/core/strata_core_tests \
    --gtest_filter='*SameSceneSameBitsOnCuda*' 2>&1 | grep -E "ERROR SUMMARY|Invalid|OK|FAIL" | head -20
fi
log bench cuda wcsph
within 70 ./build-gpu/strata_bench --device cuda --steps 50
log bench cuda dfsph
within 45 ./build-gpu/strata_bench --device cuda --solver dfsph --sizes 1000000 4000000 --steps 20
log coastal-arch finer
cuda_erode 120 "$logs/arch_0.15" --preset coastal-arch --set sim.spacing=0.15 | grep -E "particles|simulated|arch|layer|  |wall|held"
log dam-break L/d 100
within 50 ./build-gpu/strata validate dam-break --device cuda --resolution 100 --csv "$out/dam_break_100.csv" | tail -7
log ncu
if command -v ncu >/dev/null; then
  within 60 ncu --launch-skip 200 --launch-count 14 --section SpeedOfLight --section MemoryWorkloadAnalysis \
    ./build-gpu/strata_bench --device cuda --sizes 1000000 --steps 20 > "$out/ncu.txt" 2>&1
  grep -E "ForEachKernel|DeviceRadix|Memory Throughput|Compute \(SM\)|Duration|DRAM Throughput" "$out/ncu.txt" | head -60
fi
log sweep
within 150 ./build-gpu/strata_sweep --device cuda --spacings 0.3,0.2,0.15 --cfls 0.4,0.2 \
  --solvers wcsph,dfsph --resolutions 20,40,60 --duration 8 --dt-max 0.02 --out "$logs/sweep" | grep -vE "^\s+ok" | tail -45
cp "$logs"/sweep/sweep.csv "$out/sweep_gpu.csv" 2>/dev/null
cp "$logs"/sweep/sweep.md "$out/sweep_gpu.md" 2>/dev/null
log dfsph validations
within 45 ./build-gpu/strata validate dam-break --device cuda --solver dfsph --resolution 100 | tail -7
within 30 ./build-gpu/strata validate hydrostatic --device cuda --solver dfsph --resolution 40 | tail -8
log done

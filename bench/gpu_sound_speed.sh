#!/usr/bin/env bash
# One device call (issue 13): the determinism and CPU/CUDA agreement tests, then: does
# coastal-arch's erosion depend on the sound speed? The preset at 0.3 / 0.2 / 0.15 m with
# sim.max_speed 3 / 6 / 10 (c0 = 30 / 60 / 100 m/s) on CUDA: shale and limestone dissolved,
# arch, Mach, steps, wall time per run.
set -uo pipefail
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata strata_core_tests
timeout 120 ./build-gpu/tests/core/strata_core_tests --gtest_filter='*Determinism*' 2>&1 |
  grep -E "OK \]|FAILED|PASSED|CPU vs"
for v in 3 6 10; do
  for s in 0.3 0.2 0.15; do
    echo "== spacing $s m, max_speed $v m/s"
    cuda_erode 90 "/tmp/arch_${s}_$v" --preset coastal-arch --set sim.spacing=$s \
      --set sim.max_speed=$v | grep -E "simulated|Mach|shale|limestone|arch:|wall"
  done
done

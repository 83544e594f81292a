#!/usr/bin/env bash
# One device call (session 15): build (core-only + CUDA), the GPU tests, then the rigid-body
# work at sizes CI cannot afford: arch-collapse at 0.3 and 0.2 m (does the span's outcome
# depend on the spacing?), buoyancy at 16 particles per 0.5 m, spinning at 24, toppling-stack
# at 0.2 m. Each stage is capped so the call fits STRATA_GPU_DEADLINE (default 560 s).
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-560}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata strata_core_tests
S=./build-gpu/strata
log gpu tests
within 90 env STRATA_CUDA_SYNC=1 ./build-gpu/tests/core/strata_core_tests \
  --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*:SurfaceModel.*:BodyCoupling.*' 2>&1 |
  grep -E "OK \]|FAILED|PASSED|SKIP" | tail -40
for spacing in ${STRATA_ARCH_SPACINGS:-0.3 0.2}; do
  log "arch-collapse $spacing m"
  cuda_erode 130 /tmp/ac_$spacing --preset arch-collapse --set sim.spacing=$spacing | summary
done
log buoyancy 16
within 80 $S validate buoyancy --device cuda --resolution 16 | tail -8
log spinning 24
within 50 $S validate spinning --device cuda --resolution 24 | tail -6
log toppling-stack 0.2 m
cuda_erode 60 /tmp/ts --preset toppling-stack --set sim.spacing=0.2 | summary
log done

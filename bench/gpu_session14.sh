#!/usr/bin/env bash
# One device call (session 14): build (core-only + CUDA), the GPU tests with session 13's new
# CUDA paths (SolidVelocityAt, body coupling, the per-cell face filter), the benchmark,
# coastal-arch over sim.spacing x sim.solute_spacing (0.3 / 0.2 m each: where the 0.3 -> 0.2 m
# gap comes from), shapes at L/d = 16 with the per-cell face filter, buoyancy on CUDA, and
# toppling-stack (rock cut loose moving as rigid bodies) on CUDA. Each
# stage is capped so the call fits STRATA_GPU_DEADLINE (default 560 s). Logs go to stdout.
set -uo pipefail
logs=/tmp/strata-gpu-logs
deadline=${STRATA_GPU_DEADLINE:-560}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu "$logs" strata strata_bench strata_core_tests
tests=./build-gpu/tests/core/strata_core_tests
log gpu tests
within 110 env STRATA_CUDA_SYNC=1 "$tests" \
  --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*:SurfaceModel.*:BodyCoupling.*' 2>&1 |
  grep -E "OK \]|FAILED|PASSED|CPU vs CUDA|SKIP|step" | head -60
log toppling-stack cuda
cuda_erode 60 "$logs/stack" --preset toppling-stack | grep -E "particles|simulated|layer|  |wall|Mach|rigid|body|detached"
log bench
within 40 ./build-gpu/strata_bench --device cuda --sizes 1000000 4000000 --steps 30
for fluid in 0.3 0.2; do
  for solute in 0.3 0.2; do
    log "coastal-arch spacing $fluid solute $solute"
    cuda_erode 60 "$logs/arch_${fluid}_$solute" --preset coastal-arch --set sim.spacing=$fluid \
      --set sim.solute_spacing=$solute | grep -E "particles|simulated|arch|layer|  |wall|Mach"
  done
done
log buoyancy 12 cuda
within 60 ./build-gpu/strata validate buoyancy --device cuda | tail -8
log shapes L/d 16 per-cell filter
within 150 ./build-gpu/strata validate shapes --device cuda --resolution 16 --realizations 1 | tail -14
log done

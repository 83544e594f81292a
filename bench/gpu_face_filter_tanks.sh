#!/usr/bin/env bash
# One device call (issue 13): the dissolution tanks with the face filter of one rock length
# (TankSetup::faceFilter), after the GPU core tests: sampling d vs d/2 and d/2 vs d/4, shapes and calibrate at L/d 8 and
# RES, resolution 16 vs 8, each capped so the call fits STRATA_GPU_DEADLINE (default 560 s).
#   bench/gpu_face_filter_tanks.sh [RES] [REALIZATIONS]
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-560}
res=${1:-16}
k=${2:-1}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata strata_core_tests
[[ ${SKIP_CORE_TESTS:-0} == 1 ]] || {
log "GPU core tests"
within 120 ./build-gpu/tests/core/strata_core_tests \
  --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*:SurfaceModel.*' 2>&1 |
  grep -E "OK \]|FAILED|PASSED|CPU vs CUDA" | head -40
}
for n in 1 2; do
  log "sampling, solute refinement $n"
  within 60 ./build-gpu/strata validate sampling --device cuda --solute-refinement $n 2>&1 | grep -E "T50|  solute|max \||PASS|FAIL"
done
for r in 8 $res; do
  for scene in shapes calibrate; do
    log "$scene L/d $r, $k realizations"
    within 150 ./build-gpu/strata validate $scene --device cuda --resolution $r \
      --realizations $k 2>&1 | grep -vE "rock particles \(spacing" | tail -14
  done
done
log "resolution 16 vs 8"
within 150 ./build-gpu/strata validate resolution --device cuda 2>&1 |
  grep -vE "rock particles \(spacing" | tail -8
log done

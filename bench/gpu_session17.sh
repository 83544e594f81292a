#!/usr/bin/env bash
# One device call (session 17): build (core-only + CUDA), the GPU tests (the rigid-body CUDA
# paths that had not run on a GPU: RockLeftById, PositionsById, UpdateBodyParticles), then
# `calibrate` with the recession law at L/d 16 (issue 13), arch-collapse at 0.3 m on CUDA
# (issue 16). Each stage is capped so the call fits STRATA_GPU_DEADLINE (default 560 s); the
# reports are kept under $OUT. The Jacksboro river is bench/gpu_session16.sh's (a second call
# on the warm machine reuses build-gpu).
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-560}
source "$(dirname "$0")/gpu_build.sh"
out=${OUT:-/tmp/strata-out}
mkdir -p "$out"
build_core_gpu "$out/logs" strata strata_core_tests
S=./build-gpu/strata
log gpu tests
within 120 env STRATA_CUDA_SYNC=1 ./build-gpu/tests/core/strata_core_tests \
  --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*:SurfaceModel.*:BodyCoupling.*' \
  > "$out/gpu_tests.txt" 2>&1
grep -E "FAILED|PASSED|SKIPPED \]" "$out/gpu_tests.txt" | tail -20
log "calibrate, L/d ${STRATA_CAL_RES:-16}"
within 200 $S validate calibrate --device cuda --resolution "${STRATA_CAL_RES:-16}" \
  > "$out/calibrate.txt" 2>&1
tail -16 "$out/calibrate.txt"
log "arch-collapse 0.3 m"
cuda_erode 100 "$out/ac" --preset arch-collapse > "$out/arch_collapse.txt" 2>&1
summary < "$out/arch_collapse.txt" | tail -30
log done

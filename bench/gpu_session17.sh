#!/usr/bin/env bash
# Device calls of session 17: build (core-only + CUDA), then the stages named in STRATA_STAGES
# (default "tests jacksboro calibrate"), each capped so the call fits STRATA_GPU_DEADLINE
# (default 560 s), reports kept under $OUT:
#   tests      the GPU tests (the rigid-body CUDA paths RockLeftById, PositionsById and
#              UpdateBodyParticles had not run on a GPU)
#   jacksboro  issue 15's Jacksboro river at each spacing of STRATA_JB_SPACING (default 20 m)
#   spinning   `validate spinning` on CUDA at each of STRATA_SPIN_RES (default 24 32; issue 16)
#   calibrate  `calibrate` by the recession law at L/d STRATA_CAL_RES (default 16; issue 13)
#   arch       arch-collapse at STRATA_ARCH_SPACINGS (default 0.3 and 0.2 m) on CUDA (issue 16)
set -uo pipefail
source "$(dirname "$0")/gpu_build.sh"
start_gpu_call strata strata_core_tests
S=./build-gpu/strata
for stage in ${STRATA_STAGES:-tests jacksboro calibrate}; do
  case $stage in
    tests)
      log gpu tests
      within 120 env STRATA_CUDA_SYNC=1 ./build-gpu/tests/core/strata_core_tests \
        --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*:SurfaceModel.*:BodyCoupling.*' \
        > "$out/gpu_tests.txt" 2>&1
      grep -E "FAILED|PASSED|SKIPPED \]" "$out/gpu_tests.txt" | tail -20 ;;
    jacksboro)
      # The rasters go to /tmp: only the reports come back (the device's file count limit).
      mkdir -p /tmp/jb
      for s in ${STRATA_JB_SPACING:-20}; do
        log "jacksboro river, spacing $s m"
        within "${STRATA_JB_CAP:-300}" /usr/bin/time -f "wall %e s, max resident %M KB" \
          $S erode "$JACKSBORO_DEM" "/tmp/jb/jb_$s.r32" "${JACKSBORO_RIVER[@]}" \
          --set sim.spacing="$s" --device cuda > "$out/jb_$s.txt" 2>&1
        echo "exit $?"
        grep -vE "^wrote" "$out/jb_$s.txt" | tail -30
      done ;;
    spinning)
      for r in ${STRATA_SPIN_RES:-24 32}; do
        log "validate spinning, resolution $r"
        within 60 $S validate spinning --device cuda --resolution "$r" > "$out/spin_$r.txt" 2>&1
        tail -4 "$out/spin_$r.txt"
      done ;;
    calibrate)
      log "calibrate, L/d ${STRATA_CAL_RES:-16}"
      within 200 $S validate calibrate --device cuda --resolution "${STRATA_CAL_RES:-16}" \
        > "$out/calibrate.txt" 2>&1
      tail -16 "$out/calibrate.txt" ;;
    arch)
      for a in ${STRATA_ARCH_SPACINGS:-0.3 0.2}; do
        log "arch-collapse $a m"
        cuda_erode 120 "$out/ac_$a" --preset arch-collapse --set sim.spacing="$a" \
          > "$out/arch_collapse_$a.txt" 2>&1
        summary < "$out/arch_collapse_$a.txt" | tail -8
      done ;;
  esac
done
log done

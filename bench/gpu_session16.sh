#!/usr/bin/env bash
# One device call (session 16): build (core-only + CUDA), the GPU tests, then issue 15's
# Jacksboro river (bench/gpu_jacksboro.sh) at the spacings given in STRATA_JB_SPACINGS, each
# run's whole report kept under $OUT (a run cut by its cap still leaves what it printed); with
# STRATA_JB_FINER (spacings, coarse to fine) also the finest of them predicted to fit the rest.
set -uo pipefail
source "$(dirname "$0")/gpu_build.sh"
start_gpu_call strata strata_core_tests
if [[ ${STRATA_SKIP_TESTS:-0} != 1 ]]; then
  log gpu tests
  within 120 env STRATA_CUDA_SYNC=1 ./build-gpu/tests/core/strata_core_tests \
    --gtest_filter='*Determinism*:Neigh*:*Cuda*:*Gpu*:SurfaceModel.*:BodyCoupling.*' \
    > "$out/gpu_tests.txt" 2>&1
  grep -E "FAILED|PASSED|SKIPPED \]" "$out/gpu_tests.txt" | tail -20
fi
# jacksboro SPACING CAP: one run, its report in $out/jb_SPACING.txt; sets $took (wall s) when
# it finished within CAP, else leaves it empty.
jacksboro() {
  local s=$1 size
  if [[ $s == auto ]]; then size=(--set sim.max_particles=100000); else size=(--set sim.spacing=$s); fi
  log "jacksboro river, spacing $s"
  local t0=$SECONDS
  within "$2" /usr/bin/time -f "wall %e s, max resident %M KB" \
    ./build-gpu/strata erode "$JACKSBORO_DEM" "$out/jb_$s.r32" "${JACKSBORO_RIVER[@]}" "${size[@]}" --device cuda \
    > "$out/jb_$s.txt" 2>&1
  local rc=$?
  echo "exit $rc"
  grep -vE "^wrote" "$out/jb_$s.txt" | tail -45
  took=""
  ((rc == 0)) && took=$((SECONDS - t0))
}
for s in ${STRATA_JB_SPACINGS:-30 20}; do jacksboro "$s" "${STRATA_RUN_CAP:-240}"; done
# Then the finest spacing predicted to fit what is left of the call, from the last run's wall
# time and cost ~ spacing^-4 (particles ~ s^-3 in a channel of fixed depth, steps ~ s^-1).
if [[ -n ${STRATA_JB_FINER:-} && -n $took ]]; then
  left=$((deadline - SECONDS - 10))
  pick=""
  for f in $STRATA_JB_FINER; do
    predicted=$(awk -v t="$took" -v a="$s" -v b="$f" 'BEGIN { printf "%d", t * (a / b) ^ 4 }')
    ((predicted < left * 8 / 10)) && pick=$f
  done
  echo "last run ${took} s at $s m; ${left} s left; finest predicted to fit: ${pick:-none}"
  [[ -n $pick ]] && jacksboro "$pick" "$left"
fi
log done

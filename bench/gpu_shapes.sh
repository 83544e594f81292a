#!/usr/bin/env bash
# One device call (issue 13): `shapes` and `calibrate` at L/d 16 (the issue's resolution, ~16x
# the CPU's cost of the CI size), their fraction series as CSV in $OUT, under
# STRATA_GPU_DEADLINE (default 560 s). Usage: bench/gpu_shapes.sh [RESOLUTION] [REALIZATIONS]
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-560}
res=${1:-16}
k=${2:-3}
out=${OUT:-/tmp}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata
for scene in shapes calibrate; do
  log "$scene at L/d $res, $k realizations"
  within $(((deadline - SECONDS) / 2)) /usr/bin/time -f "wall %e s" ./build-gpu/strata validate \
    "$scene" --device cuda --resolution "$res" --realizations "$k" \
    --csv "$out/${scene}_${res}.csv" 2>&1 | tee "$out/${scene}_${res}.txt"
done
log "done"

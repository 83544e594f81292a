#!/usr/bin/env bash
# One device call (issue 13): the dam break at L/d 20, 40, 60 and 80 on CUDA, each front series
# as CSV in $OUT (for refitting the gate offset over every resolution), under
# STRATA_GPU_DEADLINE (default 400 s).
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-400}
out=${OUT:-/tmp}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata
for res in 20 40 60 80; do
  log "dam-break at L/d $res"
  within 150 /usr/bin/time -f "wall %e s" ./build-gpu/strata validate dam-break --device cuda \
    --resolution "$res" --csv "$out/dam_break_$res.csv" 2>&1 | grep -E "dam-break:|max rel|wall|PASS|FAIL"
done
log "done"

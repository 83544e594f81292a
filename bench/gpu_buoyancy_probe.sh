#!/usr/bin/env bash
# One device call (issue 16's buoyancy): build the core-only tree with CUDA, then hold the
# buoyancy validation's box still in its tank (strata_buoyancy_probe) at 8, 12 and 16 particles
# per 0.5 m: fully submerged, at its Archimedes draft, and the tank without it. Each stage is
# capped so the call fits STRATA_GPU_DEADLINE (default 560 s).
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-560}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata_buoyancy_probe
P=./build-gpu/strata_buoyancy_probe
for res in ${STRATA_PROBE_RESOLUTIONS:-12 16 8}; do
  log "res $res submerged"
  within 120 $P --device cuda --resolution $res --bottom 0.125 --time 4 --window 2 | grep -v "^t "
  log "res $res at draft"
  within 120 $P --device cuda --resolution $res --bottom 0.375 --time 4 --window 2 | grep -v "^t "
  log "res $res no body"
  within 120 $P --device cuda --resolution $res --no-body --time 4 --window 2 | grep -v "^t "
done
log done

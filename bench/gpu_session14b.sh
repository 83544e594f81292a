#!/usr/bin/env bash
# A second device call (session 14): the rigid-body presets on CUDA (arch-collapse, toppling-stack
# at 0.2 m), coastal-arch at 0.1 m (the convergence reference), then the
# speed-against-error sweep (bench/gpu_sweep.sh) with the time left; its CSV/Markdown go to $OUT.
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-540}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata strata_sweep
S=./build-gpu/strata
summary() { grep -vE "^wrote|^strata:"; }
log arch-collapse
within 90 /usr/bin/time -f "wall %e s" $S -q erode --preset arch-collapse --device cuda /tmp/ac 2>&1 |
  summary
log toppling-stack 0.2 m
within 50 /usr/bin/time -f "wall %e s" $S -q erode --preset toppling-stack --device cuda \
  --set sim.spacing=0.2 /tmp/ts 2>&1 | summary
log coastal-arch 0.1 m
within 40 /usr/bin/time -f "wall %e s" $S -q erode --preset coastal-arch --device cuda \
  --set sim.spacing=0.1 /tmp/a01 2>&1 | grep -E "^  |arch:|simulated|rigid|wall"
STRATA_GPU_DEADLINE=$((deadline - SECONDS - 5)) bash "$(dirname "$0")/gpu_sweep.sh"

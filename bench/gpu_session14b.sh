#!/usr/bin/env bash
# A second device call (session 14): the rigid-body presets on CUDA (arch-collapse, toppling-stack
# at 0.2 m), coastal-arch at 0.1 m (the convergence reference), then the
# speed-against-error sweep (bench/gpu_sweep.sh) with the time left; its CSV/Markdown go to $OUT.
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-540}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata strata_sweep
log arch-collapse
cuda_erode 90 /tmp/ac --preset arch-collapse | summary
log toppling-stack 0.2 m
cuda_erode 50 /tmp/ts --preset toppling-stack --set sim.spacing=0.2 | summary
log coastal-arch 0.1 m
cuda_erode 40 /tmp/a01 --preset coastal-arch --set sim.spacing=0.1 | grep -E "^  |arch:|simulated|rigid|wall"
STRATA_GPU_DEADLINE=$((deadline - SECONDS - 5)) bash "$(dirname "$0")/gpu_sweep.sh"

#!/usr/bin/env bash
# One device call (issue 13): the speed-against-error sweep with the `surface` model on CUDA,
# coastal-arch at 0.4-0.1 m with the dam break at L/d 20-80, then river-bed at 0.4-0.15 m, each
# preset for its own whole duration (16 s, 30 s); sweep.csv / sweep.md per sweep into $OUT (the sweep rewrites them after every run, so a run stopped by
# STRATA_GPU_DEADLINE, default 480 s, keeps what finished).
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-480}
out=${OUT:-/tmp}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata_sweep
sweep() {  # NAME SECONDS ARGS...: one sweep into $out/NAME-sweep.{csv,md}
  local name=$1 seconds=$2
  shift 2
  log "sweep $name"
  within "$seconds" ./build-gpu/strata_sweep --device cuda --cfls 0.4 0.2 --solvers wcsph \
    --out "/tmp/sweep-$name" "$@" | grep -vE "^\s+ok" | tail -30
  cp "/tmp/sweep-$name/sweep.csv" "$out/$name-sweep.csv" 2>/dev/null
  cp "/tmp/sweep-$name/sweep.md" "$out/$name-sweep.md" 2>/dev/null
}
sweep coastal $(((deadline - SECONDS) * 3 / 5)) --scenes coastal-arch dam-break \
  --spacings 0.4 0.3 0.2 0.15 0.1 --resolutions 20 40 80 --duration 16
sweep river $((deadline - SECONDS - 5)) --scenes river-bed --spacings 0.4 0.3 0.2 0.15 \
  --duration 30
log done

#!/usr/bin/env bash
# One device call (issue 13): coastal-arch on CUDA at 0.4-0.1 m with the face velocity averaged
# over the SPH kernel (sim.face_filter_radius = 0, the default) and over fixed radii, to see
# whether the spacing dependence of the shale's loss comes from where the water's speed at the
# rock is measured. Each run capped so the call fits STRATA_GPU_DEADLINE (default 560 s).
#   bench/gpu_face_filter.sh "RADII" "SPACINGS"
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-560}
radii=${1:-0 0.8}
spacings=${2:-0.4 0.3 0.2 0.15 0.1}
logs=/tmp/strata-gpu-logs
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu "$logs" strata
for r in $radii; do
  for s in $spacings; do
    log "coastal-arch spacing $s m, face filter $r m"
    cuda_erode 120 "$logs/arch_${r}_$s" --preset coastal-arch --set sim.spacing=$s \
      --set sim.face_filter_radius=$r | grep -E "particles|arch|shale|limestone|wall|Mach"
  done
done
for f in ${SAMPLING_FILTERS:-}; do  # the sampling tank with R = f h (experiment's environment knob)
  log "sampling, face filter $f h"
  within 100 env STRATA_EXP_FACE_FILTER=$f ./build-gpu/strata validate sampling --device cuda |
    tail -12
done
log done

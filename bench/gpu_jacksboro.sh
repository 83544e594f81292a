#!/usr/bin/env bash
# Issue 15 on the device: the whole Jacksboro tile eroded by its main river (the README's
# river-bed command) on CUDA, at the CPU's spacing (sim.max_particles = 100 k) and finer, each
# capped so the call fits STRATA_GPU_DEADLINE (default 560 s). The device image has no GDAL: the
# input is the tile warped to UTM 16N at 80 m (gdalwarp -t_srs EPSG:32616 -tr 80 80 -r bilinear,
# then gdal_translate -of ENVI) as a raw .r32 of 387 x 408 cells, carried in .deps/dem.
#   bash bench/gpu_jacksboro.sh [SPACING...]   (default: auto 30 20 14; each run capped at
#   STRATA_RUN_CAP seconds, default 240)
set -uo pipefail
deadline=${STRATA_GPU_DEADLINE:-560}
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata
spacings=("$@")
((${#spacings[@]})) || spacings=(auto 30 20 14)
for s in "${spacings[@]}"; do
  if [[ $s == auto ]]; then size=(--set sim.max_particles=100000); else size=(--set sim.spacing=$s); fi
  log "jacksboro river, spacing $s"
  within "${STRATA_RUN_CAP:-240}" /usr/bin/time -f "wall %e s, max resident %M KB" ./build-gpu/strata -q erode "$JACKSBORO_DEM" \
    "/tmp/jb_$s.r32" "${JACKSBORO_RIVER[@]}" "${size[@]}" --device cuda 2>&1 |
    grep -E "particles|spacing|simulated|Mach|river|alluvium|sandstone|wall|error"
done
log done

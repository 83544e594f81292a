#!/usr/bin/env bash
# One device call (issue 13): a preset's calibration against the spacing on CUDA. Each case (a
# comma-separated list of --set overrides; cases separated by ';') at every spacing: each
# layer's dissolved volume and fraction, the arch check, steps and wall time per run.
#   bench/gpu_calibration.sh PRESET "CASE;CASE..." "SPACING ..."
# e.g. bench/gpu_calibration.sh coastal-arch \
#        "layers[1].activation_energy=0.5;layers[1].activation_energy=0.3" "0.3 0.2 0.15 0.1"
set -uo pipefail
preset=$1
cases=$2
spacings=$3
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu /tmp/strata-gpu-logs strata
IFS=';' read -ra list <<< "$cases"
for c in "${list[@]}"; do
  sets=()
  IFS=',' read -ra kv <<< "$c"
  for x in "${kv[@]}"; do sets+=(--set "$x"); done
  for s in $spacings; do
    echo "== $preset: $c, spacing $s m"
    cuda_erode 120 /tmp/calibration_run --preset "$preset" --set sim.spacing=$s "${sets[@]}" |
      grep -E "simulated|^  [a-z]|arch:|wall" | grep -v "^wrote"
  done
done

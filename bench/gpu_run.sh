#!/usr/bin/env bash
# Builds the core-only tree with CUDA, runs the GPU tests and the benchmark (one device call).
# Usage: bench/gpu_run.sh [extra commands run after the build, in the repo root]
set -uo pipefail
out=${OUT:-/tmp/strata-gpu}
mkdir -p "$out"
source "$(dirname "$0")/gpu_build.sh"
build_core_gpu "$out" strata strata_bench strata_sweep strata_core_tests

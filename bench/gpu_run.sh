#!/usr/bin/env bash
# Builds the core-only tree with CUDA, runs the GPU tests and the benchmark (one device call).
# Usage: bench/gpu_run.sh [extra commands run after the build, in the repo root]
set -uo pipefail
out=${OUT:-/tmp/strata-gpu}
mkdir -p "$out"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$out/gpu.txt"
cmake -S . -B build-gpu -G Ninja -DSTRATA_CORE_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
  -DSTRATA_TOMLPP_INCLUDE="$PWD/.deps/include" > "$out/configure.log" 2>&1 || { tail -30 "$out/configure.log"; exit 1; }
ninja -C build-gpu strata strata_bench strata_sweep strata_core_tests > "$out/build.log" 2>&1 || { grep -E "error" "$out/build.log" | head -30; exit 1; }
echo "build ok"

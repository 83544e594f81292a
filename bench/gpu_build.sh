# Sourced by the device scripts: prints the GPU, then configures and builds the core-only tree
# with CUDA in build-gpu (toml++ carried in .deps/include), logs in $1; exits on failure.
# Usage: build_core_gpu LOGDIR TARGET...
build_core_gpu() {
  local logs=$1
  shift
  mkdir -p "$logs"
  nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | tee "$logs/gpu.txt"
  cmake -S . -B build-gpu -G Ninja -DSTRATA_CORE_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
    -DSTRATA_TOMLPP_INCLUDE="$PWD/.deps/include" > "$logs/configure.log" 2>&1 ||
    { tail -30 "$logs/configure.log"; exit 1; }
  ninja -C build-gpu "$@" > "$logs/build.log" 2>&1 || { grep -E "error" "$logs/build.log" | head -30; exit 1; }
  echo "build ok (t = ${SECONDS} s)"
}

# Sourced by the device scripts: build_core_gpu prints the GPU, then configures and builds the
# core-only tree with CUDA in build-gpu (toml++ carried in .deps/include), logs in $1; exits on
# failure. Usage: build_core_gpu LOGDIR TARGET... Also the stage helpers log, within, cuda_erode
# and summary.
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

# start_gpu_call TARGET...: the common start of a device script: $deadline (STRATA_GPU_DEADLINE,
# default 560 s), $out ($OUT, where the reports go; /tmp/strata-out without one) and the build.
start_gpu_call() {
  deadline=${STRATA_GPU_DEADLINE:-560}
  out=${OUT:-/tmp/strata-out}
  mkdir -p "$out"
  build_core_gpu "$out/logs" "$@"
}

# log WHAT: a stage header with the seconds since the script started.
log() { echo "== $* (t = ${SECONDS} s)"; }
# within N CMD...: runs CMD for at most N seconds, and never past $deadline (seconds; default
# STRATA_GPU_DEADLINE, else 560).
within() {
  local n=$1; shift
  local left=$((${deadline:-${STRATA_GPU_DEADLINE:-560}} - SECONDS))
  ((left < n)) && n=$left
  ((n <= 5)) && { echo "skipped (deadline): $*"; return 1; }
  timeout "$n" "$@"
}
# cuda_erode N OUT ARG...: `strata -q erode ARG... OUT` on CUDA (build-gpu), timed ("wall S s"),
# for at most N seconds (within); its messages on stdout.
cuda_erode() {
  local n=$1 out=$2; shift 2
  within "$n" /usr/bin/time -f "wall %e s" ./build-gpu/strata -q erode --device cuda "$@" "$out" 2>&1
}
# summary: an erode run's report without the files it wrote and strata's messages.
summary() { grep -vE "^wrote|^strata:"; }

# The README's Jacksboro river (bench/gpu_jacksboro.sh, gpu_session16.sh): the tile warped to
# UTM 16N at 80 m as a raw .r32 (the device has no GDAL; carried in .deps/dem) and its flags.
JACKSBORO_DEM=.deps/dem/jacksboro_utm16_80m.r32
JACKSBORO_RIVER=(--preset river-bed --set input.raw_width=387 --set input.raw_height=408
  --set input.cell_size=80 --set water.fill=river --set water.river_width=400
  --set water.river_depth=300 --set water.river_discharge=1e7 --set water.river_bank_width=150
  --set sim.erosion_depth=150 --set water.splash_height=100 --set sim.duration=120)

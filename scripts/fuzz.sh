#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan) in build-fuzz/ and runs each
# for SECONDS (default 30) from the committed seed corpus. Exits non-zero on any finding (crash,
# leak, UB, timeout, out-of-memory); the input is kept as build-fuzz/findings/TARGET-*: replay it
# with build-fuzz/tests/fuzz/fuzz_TARGET FILE, fix the bug, then keep the input in
# tests/fuzz/regressions/TARGET/ (the regular build replays it).
#   scripts/fuzz.sh [SECONDS] [TARGET...]    targets: preset override raw checkpoint gdal (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(preset override raw checkpoint gdal)

source scripts/sanitizer_tree.sh
configure_sanitizer_tree
cmake --build build-fuzz --parallel "$(nproc)" --target "${targets[@]/#/fuzz_}"

# One target per core at a time: each gets a whole core for its SECONDS.
fuzz() {
  local t=$1 dict=() log="build-fuzz/fuzz_$1.log"
  mkdir -p "build-fuzz/corpus/$t"  # what this machine's runs found, on top of the seeds
  [[ $t == preset || $t == override ]] && dict=(-dict=tests/fuzz/preset.dict)
  if "build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$t-" "${dict[@]}" \
    "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    echo "fuzz $t: $(grep -m1 -o 'number_of_executed_units: [0-9]*' "$log" | cut -d' ' -f2)" \
      "executions in ${seconds} s, no finding"
  else
    echo "fuzz $t: FINDING (log $log):" >&2
    grep -E -A20 '^==[0-9]+==|runtime error|ERROR: libFuzzer|Test unit written' "$log" |
      head -60 >&2
    return 1
  fi
}

mkdir -p build-fuzz/findings
status=0
running=0
for t in "${targets[@]}"; do
  if ((running >= $(nproc))); then
    wait -n || status=1
    running=$((running - 1))
  fi
  fuzz "$t" &
  running=$((running + 1))
done
while ((running > 0)); do
  wait -n || status=1
  running=$((running - 1))
done
exit "$status"

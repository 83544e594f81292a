#!/usr/bin/env bash
# strata quick start on Debian 12 (as root): installs what is missing, builds, then
#   demo: erodes the built-in coastal-arch preset into out/coastal-arch
#   test: runs the whole test suite through ctest, then each fuzz target for 30 s (clang,
#         ASan + UBSan: scripts/fuzz.sh) and a fast CPU test subset under ASan + UBSan
#         (scripts/sanitize.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-demo}
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel "$(nproc)"
case "$mode" in
  demo) exec build/strata erode --preset coastal-arch out/coastal-arch ;;
  test)
    ctest --test-dir build --output-on-failure --parallel "$(nproc)"
    bash scripts/fuzz.sh 30
    exec bash scripts/sanitize.sh
    ;;
  *) echo "usage: scripts/quickstart.sh demo|test" >&2; exit 2 ;;
esac

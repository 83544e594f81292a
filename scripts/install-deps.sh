#!/usr/bin/env bash
# Installs what strata needs on Debian 12 (as root); skips packages already present.
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config git
  libeigen3-dev libcli11-dev libgtest-dev libtomlplusplus-dev
  libgdal-dev gdal-bin libopenvdb-dev libopenvdb-tools libtbb-dev libboost-iostreams-dev
  libosmesa6-dev libpng-dev
  clang libclang-rt-14-dev llvm-14)  # fuzzing: clang, the libFuzzer runtime, llvm-symbolizer
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "strata: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Sourced by scripts/fuzz.sh and scripts/sanitize.sh: configures build-fuzz/, the one sanitizer
# tree (clang, ASan + UBSan, STRATA_FUZZ=ON, no CUDA), so that the libraries the fuzz targets
# and the sanitized unit tests share are compiled once.
configure_sanitizer_tree() {
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DSTRATA_FUZZ=ON -DSTRATA_CUDA=OFF "${launcher[@]}" \
    >build-fuzz.configure.log || { cat build-fuzz.configure.log; return 1; }
  rm -f build-fuzz.configure.log
}

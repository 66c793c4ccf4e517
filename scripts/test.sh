#!/usr/bin/env bash
# Builds (if needed) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-options.sh
if [[ ! -f build/CMakeCache.txt ]]; then
  generator_for build
  cmake -S . -B build "${generator[@]}" "${main_build_flags[@]}" ${HARMONID_CMAKE_ARGS:-}
fi
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"

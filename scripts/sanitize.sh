#!/usr/bin/env bash
# Builds harmonid with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan and
# runs the whole test suite there. Every finding is fatal (-fno-sanitize-recover=all), and
# the executable the tests run is instrumented too.
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHARMONID_SANITIZE=address,undefined \
      "${launcher[@]}" ${HARMONID_CMAKE_ARGS:-}
cmake --build build-asan -j"$(nproc)"
# A sanitizer report aborts (exit status 134 through the shell) rather than exiting with 1,
# which the tests would read as harmonid's negative verdict.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="abort_on_error=1:print_stacktrace=1"
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --timeout 1500

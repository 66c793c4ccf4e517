#!/usr/bin/env bash
# Builds harmonid with clang, AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize and runs the whole test suite there. Every finding is fatal
# (-fno-sanitize-recover=all), and the executable the tests run is instrumented too. The same
# build holds the libFuzzer targets (fuzz/), which scripts/fuzz.sh then runs. Last, the clang
# build must write exactly what the gcc build in build/ writes for every shipped model
# (scripts/outputs.sh). The Python module is left out: an instrumented extension would need
# the sanitizers' runtime preloaded into the interpreter.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer-options.sh
configure_sanitize_build
cmake --build build-sanitize -j"$(nproc)"
# A sanitizer report aborts (exit status 134 through the shell) rather than exiting with 1,
# which the tests would read as harmonid's negative verdict.
# Not the reports' typesetting (label layout): TeX's line breaking is the same in any build;
# nor the tests that run none of harmonid's code (label without-harmonid: the sympy derivations).
# outputs.reproducible too: the comparison with the gcc build below runs the sanitized
# program twice and compares those two runs in full, which is that test.
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" --timeout 1500 -LE 'layout|without-harmonid' \
      -E '^outputs\.reproducible$'
# The two compilers' builds print and write the same bytes: no order of GiNaC's, no
# floating-point evaluation order and no standard-library random distribution reaches the
# output. CI (.ci/run) has built build/ with gcc before. The design searches are left out,
# with the reports whose optimal-programs section they fill: their exchange steps (and the
# approximate solver's, near the boundary where the nuisance parameters drop out) choose
# among candidates whose criterion values tie to the last bits, and the two compilers' code
# does not round those alike, so they may end in different programs: on the reports' coarse
# 10 deg step with 2 starts, of efficiency bounds up to 0.6 % apart (each build alone
# repeats its own exactly: the two runs of the clang build are compared in full).
if [[ -x build/cli/harmonid ]]; then
  bash scripts/same-outputs.sh --skip 'design*' --skip 'report*' build/cli/harmonid \
       build-sanitize/cli/harmonid build-sanitize/cli/harmonid
else
  echo "sanitize.sh: no gcc build in build/ to compare the outputs with (bash scripts/test.sh makes it);" \
       "the sanitized program's own runs only" >&2
  bash scripts/same-outputs.sh build-sanitize/cli/harmonid build-sanitize/cli/harmonid
fi

# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: how the sanitizers report, and how their
# common build directory, build-sanitize, is made.
# CLN keeps a few bytes of its start-up allocations to the end of the process; those, and
# only those, are suppressed (scripts/lsan.supp).
# AddressSanitizer records the call stack of every allocation and release, for the "allocated
# by" and "freed by" parts of a report; with GiNaC's and CLN's many small allocations that
# recording was a third of the sanitized suite's time. Two frames (the allocator and its
# caller) keep the place in a report and save that time; every access is checked as before,
# and a report's own stack is whole. To see the full allocation stacks of a finding, run it
# again with ASAN_OPTIONS=...:malloc_context_size=30 (the default).
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:malloc_context_size=2"
export UBSAN_OPTIONS="abort_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp:print_suppressions=0"

# The clang build with AddressSanitizer, UndefinedBehaviorSanitizer and the libFuzzer targets,
# made once. -O1 and line tables only: the sanitizers' reports need file and line, not full
# debug information; the heaviest files compile in 15-20 % less CPU time than with -O2 -g.
configure_sanitize_build() {
  [[ -f build-sanitize/CMakeCache.txt ]] && return 0
  source scripts/build-options.sh
  generator_for build-sanitize
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S . -B build-sanitize "${generator[@]}" -DCMAKE_CXX_COMPILER=clang++ \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
        -DHARMONID_SANITIZE=address,undefined -DHARMONID_FUZZ=ON -DHARMONID_BENCH=OFF -DHARMONID_PYTHON=OFF \
        "${launcher[@]}" >/dev/null
}

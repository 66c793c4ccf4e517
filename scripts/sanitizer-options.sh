# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: how the sanitizers report.
# CLN keeps a few bytes of its start-up allocations to the end of the process; those, and
# only those, are suppressed (scripts/lsan.supp).
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="abort_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp:print_suppressions=0"

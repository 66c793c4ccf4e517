#!/usr/bin/env bash
# Runs the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) for SECONDS each
# (default 60), on corpora seeded from models/ and fuzz/corpus/, with a fixed seed (-seed=1).
# Runs are alike, not identical: the coverage that steers the mutations varies by a few
# percent from run to run, so a finding is kept as its input. They live in build-sanitize, the
# sanitizer build of scripts/sanitize.sh; this script configures and builds only them if
# that build is not there yet.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]      TARGET: model program analyze
#   bash scripts/fuzz.sh ci                         CI's bounded run: a fixed number of
#     executions per target (about a minute each on one core), -seed=1, from the shipped
#     seeds alone on a clean checkout
# The targets run side by side, one per core, the longest first.
# New inputs stay in build-sanitize/corpus/TARGET; a crash is written to
# build-sanitize/crashes/ and ends the script with status 1 (turn it into a test in
# tests/robustness/).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
# The longest bounded run first (analyze, about twice program's), so that the other two share
# the second core and neither waits for a core at the end.
((${#targets[@]})) || targets=(analyze program model)
declare -A ci_runs=([model]=12000 [program]=400000 [analyze]=12000)
source scripts/sanitizer-options.sh
build=build-sanitize

configure_sanitize_build
cmake --build $build -j"$(nproc)" --target "${targets[@]/#/harmonid_fuzz_}"

mkdir -p $build/crashes
# One target's run; its log is $build/TARGET.log, its exit status $build/TARGET.status.
fuzz_one() {
  local t=$1
  local corpus="$build/corpus/$t"
  # The bounded run starts from the shipped seeds alone, every time.
  [[ $seconds == ci ]] && corpus="$build/corpus-ci/$t" && rm -rf "$corpus"
  mkdir -p "$corpus"
  cp -n fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  case "$t" in
    model) cp -n models/*.yaml "$corpus"/ ;;
    program) cp -n models/programs/*.csv "$corpus"/ ;;
  esac
  local dict=()
  [[ -f "fuzz/$t.dict" ]] && dict=(-dict="fuzz/$t.dict")
  local bound
  if [[ $seconds == ci ]]; then
    bound=(-runs="${ci_runs[$t]}")
  else
    bound=(-max_total_time="$seconds")
  fi
  local rc=0
  ASAN_OPTIONS="$ASAN_OPTIONS:abort_on_error=0" \
    "$build/fuzz/harmonid_fuzz_$t" "$corpus" "${dict[@]}" "${bound[@]}" -seed=1 \
    -timeout=20 -rss_limit_mb=2560 -max_len=8192 -print_final_stats=1 \
    -artifact_prefix="$build/crashes/$t-" >"$build/$t.log" 2>&1 || rc=$?
  echo "$rc" >"$build/$t.status"
}

# The targets run side by side, as many at once as there are cores: each is one process with
# its own corpus, seed and bound, so what runs beside it does not change its inputs.
# A target starts as soon as any running one ends (wait -n), not the one started first.
jobs=$(nproc 2>/dev/null || echo 2)
running=0
for ((i = 0; i < ${#targets[@]}; ++i)); do
  t=${targets[i]}
  if [[ $seconds == ci ]]; then echo "== $t: ${ci_runs[$t]} executions"; else echo "== $t: ${seconds} s"; fi
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
wait || true
status=0
for t in "${targets[@]}"; do
  rc=$(cat "$build/$t.status" 2>/dev/null || echo 1)
  echo "== $t:"
  grep -E "^#[0-9]+ +(INITED|DONE)|^stat::(number_of_executed_units|peak_rss_mb)|ERROR|runtime error|SUMMARY" \
    "$build/$t.log" || true
  if ((rc)); then
    echo "== $t: FAILED with status $rc (see $build/$t.log and $build/crashes/)"
    status=1
  else
    echo "== $t: clean"
  fi
done
exit $status

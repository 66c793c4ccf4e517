#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) in build-fuzz
# and runs each for SECONDS (default 60), on corpora seeded from models/ and fuzz/corpus/.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]      TARGET: model program analyze
# New inputs stay in build-fuzz/corpus/TARGET; a crash is written to build-fuzz/crashes/
# and ends the script with status 1 (turn it into a test in tests/robustness/).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(model program analyze)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DHARMONID_FUZZ=ON -DHARMONID_SANITIZE=address,undefined -DHARMONID_TESTS=OFF \
      "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/harmonid_fuzz_}"

mkdir -p build-fuzz/crashes
status=0
for t in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$t"
  mkdir -p "$corpus"
  cp -n fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  case "$t" in
    model) cp -n models/*.yaml "$corpus"/ ;;
    program) cp -n models/programs/*.csv "$corpus"/ ;;
  esac
  dict=()
  [[ -f "fuzz/$t.dict" ]] && dict=(-dict="fuzz/$t.dict")
  echo "== $t: ${seconds} s"
  set +e
  UBSAN_OPTIONS=print_stacktrace=1 \
    "build-fuzz/fuzz/harmonid_fuzz_$t" "$corpus" "${dict[@]}" -max_total_time="$seconds" \
    -timeout=20 -rss_limit_mb=2560 -max_len=8192 -print_final_stats=1 \
    -artifact_prefix="build-fuzz/crashes/$t-" >"build-fuzz/$t.log" 2>&1
  rc=$?
  set -e
  grep -E "^#[0-9]+ +(INITED|DONE)|^stat::(number_of_executed_units|peak_rss_mb)|ERROR|runtime error|SUMMARY" \
    "build-fuzz/$t.log" || true
  if ((rc)); then
    echo "== $t: FAILED with status $rc (see build-fuzz/$t.log and build-fuzz/crashes/)"
    status=1
  else
    echo "== $t: clean"
  fi
done
exit $status

#!/usr/bin/env bash
# Runs scripts/outputs.sh once for each EXECUTABLE given (the same one several times, or
# builds by different compilers), one run after the other, and fails,
# printing the differences, unless every run wrote exactly the same files, byte for byte.
#
#   bash scripts/same-outputs.sh build/cli/harmonid build/cli/harmonid build/cli/harmonid
#   bash scripts/same-outputs.sh --skip 'design*' --skip 'report*' \
#        build/cli/harmonid build-sanitize/cli/harmonid build-sanitize/cli/harmonid
#
# --skip GLOB leaves out the files whose names match GLOB (diff -x) where two different
# executables are compared; a run of an executable given before is compared with that
# executable's first run in full. The second example checks that the sanitizer build repeats
# itself exactly and writes what the gcc build writes, design and report files aside.
set -euo pipefail
skip=()
while [[ ${1:-} == --skip ]]; do
  [[ $# -ge 2 ]] || { echo "same-outputs.sh: --skip needs a file name pattern" >&2; exit 2; }
  skip+=(-x "$2")
  shift 2
done
[[ $# -ge 2 ]] || { echo "usage: same-outputs.sh [--skip GLOB]... EXECUTABLE EXECUTABLE..." >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/harmonid-outputs.XXXXXX")
trap 'rm -rf "$work"' EXIT
exes=("$@")
n=${#exes[@]}
# One run after the other: outputs.sh runs a run's commands side by side, one per core.
for ((i = 0; i < n; ++i)); do
  bash "$here/outputs.sh" "${exes[i]}" "$work/$i" || { echo "same-outputs.sh: run $((i + 1)) failed" >&2; exit 1; }
done
files=$(find "$work/0" -type f | wc -l)
status=0
for ((k = 1; k < n; ++k)); do
  # The first earlier run of the same executable, in full; else run 1, with the skips.
  ref=0
  opts=("${skip[@]}")
  for ((j = 0; j < k; ++j)); do
    if [[ ${exes[j]} == "${exes[k]}" ]]; then
      ref=$j
      opts=()
      break
    fi
  done
  if ! diff -r "${opts[@]}" "$work/$ref" "$work/$k" >"$work/diff" 2>&1; then
    echo "== outputs of run $((k + 1)) (${exes[k]}) differ from run $((ref + 1)) (${exes[ref]}):"
    head -n 200 "$work/diff"
    status=1
  fi
done
if [[ $status -eq 0 ]]; then
  echo "== $n runs wrote the same $files files"
fi
exit $status

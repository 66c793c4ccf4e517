#!/usr/bin/env bash
# Runs scripts/outputs.sh once for each EXECUTABLE given (the same one several times, or
# builds by different compilers) and fails, printing the differences, unless every run wrote
# exactly the same files, byte for byte.
#
#   bash scripts/same-outputs.sh build/cli/harmonid build/cli/harmonid build/cli/harmonid
#   bash scripts/same-outputs.sh build/cli/harmonid build-sanitize/cli/harmonid
set -euo pipefail
#   bash scripts/same-outputs.sh --skip 'design*' --skip 'report*' build/cli/harmonid build-sanitize/cli/harmonid
#
# --skip GLOB leaves out of the comparison the files whose names match GLOB (diff -x).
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
i=0
for exe in "${exes[@]}"; do
  bash "$here/outputs.sh" "$exe" "$work/$i"
  i=$((i + 1))
done
files=$(find "$work/0" -type f | wc -l)
status=0
for ((k = 1; k < i; ++k)); do
  if ! diff -r "${skip[@]}" "$work/0" "$work/$k" >"$work/diff" 2>&1; then
    echo "== outputs of run $((k + 1)) (${exes[k]}) differ from run 1 (${exes[0]}):"
    head -n 200 "$work/diff"
    status=1
  fi
done
if [[ $status -eq 0 ]]; then
  echo "== $i runs wrote the same $files files"
fi
exit $status

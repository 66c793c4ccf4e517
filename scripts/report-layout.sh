#!/usr/bin/env bash
# Typesets one model's report in one language, as `harmonid report` does, and fails on every
# line, formula or table wider than the text by more than LIMIT points (TeX's "Overfull
# \hbox"), printing each with the report's source lines it comes from, and on every figure
# or table taller than the page ("Float too large"), which runs off its foot. The report is the
# fullest one: with the appendix of exercises. ARGS go to `harmonid report` (--fix A=90 for a
# model whose programs need a fixed angle's value).
#   scripts/report-layout.sh HARMONID MODEL LANG [LIMIT=3 [ARGS...]]
set -euo pipefail
harmonid=$1 model=$2 lang=$3 limit=${4:-3}
shift $(($# < 4 ? $# : 4))
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$harmonid" report "$model" --lang "$lang" --exercises "$@" -o "$dir/report.tex" >/dev/null
cd "$dir"
# Draft mode: TeX typesets and logs all the same, and writes no PDF, which nothing here reads.
for pass in 1 2; do  # the second pass settles the long tables' column widths
  if ! pdflatex -draftmode -interaction=nonstopmode -halt-on-error report.tex >/dev/null 2>&1; then
    echo "report-layout: $model ($lang) does not typeset:" >&2
    grep -A3 '^!' report.log >&2 || tail -20 report.log >&2
    exit 1
  fi
done
bad=0
while IFS= read -r line; do
  width=$(sed -E 's/^Overfull \\hbox \(([0-9.]+)pt.*/\1/' <<<"$line")
  if awk -v w="$width" -v l="$limit" 'BEGIN { exit !(w > l) }'; then
    bad=1
    echo "$model ($lang): $line" >&2
    if [[ $line =~ lines\ ([0-9]+)--([0-9]+) ]]; then
      sed -n "${BASH_REMATCH[1]},${BASH_REMATCH[2]}p" report.tex | cut -c1-160 | sed 's/^/    /' >&2
    fi
  fi
done < <(grep -a '^Overfull \\hbox (' report.log || true)
while IFS= read -r line; do
  bad=1
  echo "$model ($lang): $line" >&2
done < <(grep -a 'Float too large for page' report.log || true)
exit $bad

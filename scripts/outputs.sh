#!/usr/bin/env bash
# Writes what harmonid prints and writes for the shipped models into DIR, one file per
# output: analyze (text, --json, --latex) of every model (`harmonid models`), and examples of
# verify, design, design --compare, simulate, estimate and report (.tex, both languages) on
# the seed, and of simulate and estimate on the model with mountings; with each command's
# standard error and exit status. The same executable run twice, or two builds of the same
# source (gcc and clang), must write the same bytes (scripts/same-outputs.sh compares them).
# The commands run side by side, as many at once as there are cores (HARMONID_JOBS sets
# another number); each writes files of its own, so the order they finish in is not seen.
#
#   bash scripts/outputs.sh EXECUTABLE DIR
set -euo pipefail
exe=$(realpath "$1")
dir=$2
root=$(cd "$(dirname "$0")/.." && pwd)
programs=$root/models/programs
truth=$root/models/truth/dtg-horizontal-stand.yaml
mkdir -p "$dir"
cd "$dir"  # files are written under relative names, so that DIR does not enter the output

width=${HARMONID_JOBS:-$(nproc 2>/dev/null || echo 2)}
# one NAME ARGS...: stdout to NAME.out, stderr to NAME.err, the exit status to NAME.status.
one() {
  local name=$1
  shift
  local status=0
  "$exe" "$@" >"$name.out" 2>"$name.err" || status=$?
  echo "$status" >"$name.status"
}
# slot: returns once fewer than $width commands run in the background.
slot() {
  while (($(jobs -rp | wc -l) >= width)); do wait -n || true; done
}
# run NAME ARGS...: one command in the background.
run() {
  slot
  one "$@" &
}

# The longest commands first, so that no core idles at the end.
run report.en report dtg-horizontal-stand --step 10 --starts 2 -o report.en.tex
run report.ru report dtg-horizontal-stand --step 10 --starts 2 --lang ru --explain -o report.ru.tex

models=$("$exe" models | awk '{print $1}')
[[ -n $models ]] || { echo "outputs.sh: no shipped models" >&2; exit 1; }
for m in $models; do
  run "$m.analyze" analyze "$m"
  run "$m.analyze.json" analyze "$m" --json -
  run "$m.analyze.latex" analyze "$m" --latex "$m.analyze.tex"
done
run seed.A90.analyze analyze dtg-horizontal-stand --fix A=90 --json seed.A90.analyze.json
run seed.ru.latex analyze dtg-horizontal-stand --lang ru --latex seed.ru.tex
run seed.seed7 analyze dtg-horizontal-stand --seed 7

run verify.3x6 verify dtg-horizontal-stand --program "$programs/dtg-3x6.csv" --fix A=90 --json verify.3x6.json
run verify.3x3 verify dtg-horizontal-stand --program "$programs/dtg-3x3.csv" --fix A=90
run verify.3x4 verify dtg-horizontal-stand --program "$programs/dtg-3x4-from0.csv" --fix A=90
run verify.six verify accelerometer-triad-six-position --program "$programs/accelerometer-six-position.csv" \
  --json verify.six.json

run design.free design dtg-horizontal-stand --fix A=90 --criterion D --positions 18 --out design.free.csv \
  --json design.free.json
run design.grid design dtg-horizontal-stand --fix A=90 --grid alpha1=3,alpha2=6 --seed 2
run design.compare design dtg-horizontal-stand --fix A=90 --criterion D --compare --starts 2 \
  --json design.compare.json

run simulate simulate dtg-horizontal-stand --program "$programs/dtg-3x6.csv" --truth "$truth" --fix A=90 \
  --trials 200 --seed 3 --json simulate.json --write-data simulate.data.csv
run simulate.A60 simulate dtg-horizontal-stand --program "$programs/dtg-3x6.csv" --truth "$truth" --fix A=60 \
  --omit er3,gP --trials 100

run estimate estimate dtg-horizontal-stand --program-data "$programs/dtg-3x6-data.csv" --json estimate.json

# The estimate reads the data the simulation writes: the two run one after the other.
mountings=gyro-triad-single-axis-mountings
slot
{
  one simulate.mountings simulate $mountings --program "$programs/gyro-triad-mountings-2x3.csv" \
    --truth "$root/models/truth/$mountings.yaml" --trials 100 --seed 2 --json simulate.mountings.json \
    --write-data simulate.mountings.data.csv
  one estimate.mountings estimate $mountings --program-data simulate.mountings.data.csv --omit lev --json -
} &
wait

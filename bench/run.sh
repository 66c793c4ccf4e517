#!/usr/bin/env bash
# Builds harmonid with its benchmarks, runs all of them and writes the figures into
# bench/README.md: the in-process stages (Google Benchmark), whole-process timings of
# `harmonid analyze` and `harmonid design` on the shipped models, the scaling family
# (bench/generate.py) and the sympy peer (bench/peers/sympy_peer.py), medians of several runs.
#
#   bash bench/run.sh [--runs N] [--quick]
#
# --quick: fewer repetitions and the peer only up to K = 4 (a smoke run; the README figures
# should come from a full run). Environment: BUILD_DIR (default build), PYTHON, PEER_TIMEOUT
# (seconds one peer run may take, default 300; a model it cannot finish is reported so).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${BUILD_DIR:-build}"
# The system's interpreter first: python3-sympy and python3-yaml are Debian packages.
py="${PYTHON:-$(command -v /usr/bin/python3 || command -v python3)}"
runs=7
quick=0
while (($#)); do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --quick) quick=1; runs=3; shift ;;
    *) echo "usage: bash bench/run.sh [--runs N] [--quick]" >&2; exit 2 ;;
  esac
done
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHARMONID_BENCH=ON ${HARMONID_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"$(nproc)" --target harmonid harmonid_bench
mkdir -p "$build/bench/models"
"$py" bench/generate.py "$build/bench/models"
models=("$build"/bench/models/seed-x{1,2,4,8,16,32}.yaml "$build/bench/models/strapdown.yaml")
"$build/bench/harmonid_bench" --benchmark_repetitions="$runs" --benchmark_report_aggregates_only=true \
  --benchmark_out="$build/bench/stages.json" --benchmark_out_format=json "${models[@]}"
"$py" bench/measure.py --build "$build" --runs "$runs" --stages "$build/bench/stages.json" \
  --peer-timeout "${PEER_TIMEOUT:-300}" $( ((quick)) && echo --quick ) --readme bench/README.md
# design, --compare and the PDF report of every shipped model (appended to the README).
"$py" bench/shipped.py --build "$build" --runs "$( ((quick)) && echo 1 || echo 3 )" --readme bench/README.md

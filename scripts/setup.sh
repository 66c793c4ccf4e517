#!/usr/bin/env bash
# Installs what harmonid needs from Debian's packages, builds it, and runs the main job:
# the analysis of the shipped seed model, with its PDF report, into out/.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
          libginac-dev libcln-dev libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev
          nlohmann-json3-dev catch2 libbenchmark-dev
          texlive-latex-base texlive-latex-recommended texlive-pictures texlive-lang-cyrillic
          texlive-fonts-recommended cm-super poppler-utils
          python3 python3-sympy python3-yaml time
          clang libclang-rt-dev
          pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
          jupyter-nbconvert python3-ipykernel python3-nbformat python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

source scripts/build-options.sh
generator_for build
cmake -S . -B build "${generator[@]}" "${main_build_flags[@]}" ${HARMONID_CMAKE_ARGS:-}
cmake --build build -j"$(nproc)"

mkdir -p out
./build/cli/harmonid analyze dtg-horizontal-stand --json out/dtg-horizontal-stand.json | tee out/dtg-horizontal-stand.txt
./build/cli/harmonid analyze dtg-horizontal-stand --fix A=90 --json out/dtg-horizontal-stand-A90.json > out/dtg-horizontal-stand-A90.txt
./build/cli/harmonid report dtg-horizontal-stand -o out/dtg-horizontal-stand.pdf
echo "Wrote out/dtg-horizontal-stand.{txt,json,pdf} and out/dtg-horizontal-stand-A90.{txt,json}"

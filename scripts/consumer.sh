#!/usr/bin/env bash
# Installs a build of harmonid into a scratch prefix and builds and runs tests/consumer, a
# project of its own, against the installation: find_package(harmonid), harmonid::numeric,
# the seed's exact analysis from the installed model (rank 8 of 10 parameters). Fails on any
# error, and if the installed package names the source or build tree, or lacks a header of
# a layer or a file of models/. With --python PY (a build with the Python module), the
# installed module must import with PY from the installation's site directory and analyze a
# model only the installation has.
#
#   bash scripts/consumer.sh [--config CFG] [--compiler CXX] [--launcher L] [--generator G] [--python PY] BUILD WORK
#
# The options are the main build's (CTest's consumer.find_package passes them), so the
# consumer compiles with the same compiler and ccache. WORK is emptied first.
set -euo pipefail
config="" compiler="" launcher="" generator="" python=""
while [[ $# -gt 2 ]]; do
  case $1 in
    --config) config=$2 ;;
    --compiler) compiler=$2 ;;
    --launcher) launcher=$2 ;;
    --generator) generator=$2 ;;
    --python) python=$2 ;;
    *) echo "consumer.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
[[ $# -eq 2 ]] || { echo "usage: consumer.sh [--config CFG] [--compiler CXX] [--launcher L] [--generator G] [--python PY] BUILD WORK" >&2; exit 2; }
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
work=$2
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
prefix=$work/prefix

fail() { echo "consumer.sh: $*" >&2; exit 1; }

install_args=(--install "$build" --prefix "$prefix")
[[ -n $config ]] && install_args+=(--config "$config")
cmake "${install_args[@]}" > "$work/install.log" || { cat "$work/install.log" >&2; fail "cmake --install failed"; }

# The installed package stands on its own: no path into the source or build tree.
cmakedir=$(dirname "$(find "$prefix" -name harmonidConfig.cmake -print -quit)")
[[ $cmakedir != . ]] || fail "no harmonidConfig.cmake under $prefix"
if grep -rlF -e "$src" -e "$build" "$cmakedir"; then
  fail "the installed CMake files above name the source or build tree"
fi
for layer in symbolic numeric reports; do
  diff <(cd "$src/$layer" && ls -- *.h) <(cd "$prefix/include/harmonid/$layer" && ls) ||
    fail "the installed headers of $layer differ from $layer/*.h (< source, > installed)"
done
diff -r "$src/models" "$prefix/share/harmonid/models" || fail "the installed models differ from models/"

configure_args=(-S "$src/tests/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix"
                -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
[[ -n $generator ]] && configure_args+=(-G "$generator")
[[ -n $config ]] && configure_args+=(-DCMAKE_BUILD_TYPE="$config")
[[ -n $compiler ]] && configure_args+=(-DCMAKE_CXX_COMPILER="$compiler")
[[ -n $launcher ]] && configure_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
cmake "${configure_args[@]}"
build_args=(--build "$work/build")
[[ -n $config ]] && build_args+=(--config "$config")
cmake "${build_args[@]}"

consumer=$(find "$work/build" -name harmonid_consumer -type f -perm -u+x -print -quit)
[[ -n $consumer ]] || fail "the consumer was not built"
"$consumer" "$prefix/share/harmonid/models/dtg-horizontal-stand.yaml" 8 10

# The installed program finds its models in the installation, not in the source tree: a
# model only the installation has resolves by name.
cp "$prefix/share/harmonid/models/dtg-horizontal-stand.yaml" "$prefix/share/harmonid/models/installed-only.yaml"
(cd "$work" && env -u HARMONID_MODELS "$prefix/bin/harmonid" analyze installed-only --no-checks \
   > "$work/analyze.txt") || fail "the installed harmonid did not find a model of its installation"

# The installed Python module: found by PY in the installation's site directory, free of
# paths into the source or build tree, and finding the installation's models.
if [[ -n $python ]]; then
  init=$(find "$prefix" -path '*/harmonid/__init__.py' -print -quit)
  [[ -n $init ]] || fail "no Python package harmonid under $prefix"
  site=$(dirname "$(dirname "$init")")
  if grep -rlF -e "$src" -e "$build" --include='*.py' "$site/harmonid"; then
    fail "the installed Python files above name the source or build tree"
  fi
  (cd "$work" && env -u HARMONID_MODELS PYTHONPATH="$site" "$python" -c '
import sys, harmonid
assert harmonid.__file__.startswith(sys.argv[1]), harmonid.__file__
a = harmonid.load("installed-only").analyze(checks=False)
assert (a.rank, len(a.parameters)) == (8, 10), (a.rank, len(a.parameters))
print("the installed module:", harmonid.__file__, "rank", a.rank)' "$site/harmonid") ||
    fail "the installed Python module did not analyze a model of its installation"
fi
echo "consumer.sh: the installed package builds, links and analyzes the seed"

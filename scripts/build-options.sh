# Sourced by the build scripts (setup.sh, test.sh, sanitize.sh, fuzz.sh): how they make a
# build directory.
#
# `generator_for DIR` sets the array `generator`: Ninja for a new directory where it is
# installed. Ninja starts compiling a target's files while the libraries it links are still
# compiling (the Makefiles wait for them to be linked), so both cores stay busy across the
# layers. An existing build directory keeps the generator it was made with.
generator_for() {
  generator=()
  if [[ ! -f $1/CMakeCache.txt ]] && command -v ninja >/dev/null; then
    generator=(-G Ninja)
  fi
}

# The main build (build/): optimized, with line tables for backtraces and profilers (-g1)
# rather than full debug information, which costs a quarter of the compile time
# (docs/development.md). Configure a directory by hand for a debugger's view of variables.
main_build_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG")

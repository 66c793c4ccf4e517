cmake_minimum_required(VERSION 3.20)
project(harmonid VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HARMONID_WERROR "Treat warnings as errors" OFF)
option(HARMONID_TESTS "Build the test suite" ON)
set(HARMONID_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined (errors are fatal)")
option(HARMONID_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

# Sanitizers apply to every target, so the libraries, the tests and the executable run the
# same instrumented code; no error is recoverable, so undefined behaviour fails the test.
if(HARMONID_SANITIZE)
  add_compile_options(-fsanitize=${HARMONID_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HARMONID_SANITIZE})
endif()
# Fuzzing instruments every library for coverage; the fuzz targets link libFuzzer's main.
if(HARMONID_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HARMONID_FUZZ needs clang (cmake -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
option(HARMONID_STATIC_DEPS "Link GiNaC, CLN, GMP, yaml-cpp and the C++ runtime statically where \
their archives are installed (a third of the start-up time of a run is dynamic linking)" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.7)
pkg_check_modules(CLN REQUIRED IMPORTED_TARGET cln)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# UndefinedBehaviorSanitizer checks harmonid's code, not the inline code of the libraries it
# uses (Eigen, GiNaC, CLN): its checks in their many small inline functions (Eigen's
# evaluators and block accessors, GiNaC's handles) kept them from being inlined, which made the
# sanitized test suite run about twice as long. AddressSanitizer still checks every access,
# the libraries' inline code included.
if(HARMONID_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  get_target_property(HARMONID_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  find_path(HARMONID_GINAC_INCLUDE ginac/ginac.h HINTS ${GINAC_INCLUDE_DIRS})
  find_path(HARMONID_CLN_INCLUDE cln/cln.h HINTS ${CLN_INCLUDE_DIRS})
  set(HARMONID_SANITIZER_IGNORE "${CMAKE_BINARY_DIR}/sanitizer-ignore.txt")
  set(HARMONID_IGNORE_TEXT "[undefined]\n")
  foreach(dir IN LISTS HARMONID_EIGEN_INCLUDE)
    string(APPEND HARMONID_IGNORE_TEXT "src:${dir}/*\n")
  endforeach()
  if(HARMONID_GINAC_INCLUDE)
    string(APPEND HARMONID_IGNORE_TEXT "src:${HARMONID_GINAC_INCLUDE}/ginac/*\n")
  endif()
  if(HARMONID_CLN_INCLUDE)
    string(APPEND HARMONID_IGNORE_TEXT "src:${HARMONID_CLN_INCLUDE}/cln/*\n")
  endif()
  file(WRITE "${HARMONID_SANITIZER_IGNORE}" "${HARMONID_IGNORE_TEXT}")
  add_compile_options(-fsanitize-ignorelist=${HARMONID_SANITIZER_IGNORE})
endif()
# In the sanitizer builds Eigen's own assertions are on (its index and size checks, which
# NDEBUG turns off elsewhere): they catch the bad index inside Eigen's inline code that
# UndefinedBehaviorSanitizer no longer sees there (a row() of an empty matrix). A header
# forced into every file defines eigen_assert before Eigen reads it; a failed assertion
# prints itself and aborts, as a sanitizer's report does.
if(HARMONID_SANITIZE)
  set(HARMONID_EIGEN_ASSERT "${CMAKE_BINARY_DIR}/eigen-assert.h")
  file(WRITE "${HARMONID_EIGEN_ASSERT}" [=[
// Written by CMake for the sanitizer builds: Eigen's assertions on, whatever NDEBUG says.
#pragma once
#include <cstdio>
#include <cstdlib>
#define HARMONID_EIGEN_ASSERTIONS 1
#define eigen_assert(x)                                                                        \
  do {                                                                                         \
    if (!static_cast<bool>(x)) {                                                               \
      std::fprintf(stderr, "%s:%d: Eigen assertion failed: %s\n", __FILE__, __LINE__, #x);    \
      std::abort();                                                                            \
    }                                                                                          \
  } while (false)
]=])
  add_compile_options(-include ${HARMONID_EIGEN_ASSERT})
endif()
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(benchmark QUIET)
option(HARMONID_BENCH "Build the benchmarks (bench/; default: when Google Benchmark is installed)"
       ${benchmark_FOUND})

# The layers link these three instead of the packages' targets. A short run of harmonid
# (the seed's analysis takes a few milliseconds) spends most of its time starting up:
# relocating and binding the symbols of libginac, libcln and libstdc++ and faulting in their
# pages. Static archives, fmt compiled into the program, and a static C++ runtime leave only
# libc and libm to the dynamic linker.
add_library(harmonid_algebra INTERFACE)
add_library(harmonid_yaml INTERFACE)
add_library(harmonid_fmt INTERFACE)
set(HARMONID_STATIC_LINKED OFF)
set(HARMONID_RUNTIME_LINK_OPTIONS)
if(HARMONID_STATIC_DEPS)
  find_library(HARMONID_GINAC_A NAMES libginac.a HINTS ${GINAC_LIBRARY_DIRS})
  find_library(HARMONID_CLN_A NAMES libcln.a HINTS ${CLN_LIBRARY_DIRS})
  find_library(HARMONID_GMP_A NAMES libgmp.a)
  find_library(HARMONID_YAML_A NAMES libyaml-cpp.a)
  if(HARMONID_GINAC_A AND HARMONID_CLN_A AND HARMONID_GMP_A AND HARMONID_YAML_A
     AND TARGET fmt::fmt-header-only)
    set(HARMONID_STATIC_LINKED ON)
  endif()
endif()
if(HARMONID_STATIC_LINKED)
  target_include_directories(harmonid_algebra INTERFACE ${GINAC_INCLUDE_DIRS} ${CLN_INCLUDE_DIRS})
  target_link_libraries(harmonid_algebra INTERFACE ${HARMONID_GINAC_A} ${HARMONID_CLN_A} ${HARMONID_GMP_A}
                        ${CMAKE_DL_LIBS})
  get_target_property(HARMONID_YAML_INCLUDES yaml-cpp INTERFACE_INCLUDE_DIRECTORIES)
  if(HARMONID_YAML_INCLUDES)
    target_include_directories(harmonid_yaml INTERFACE ${HARMONID_YAML_INCLUDES})
  endif()
  target_link_libraries(harmonid_yaml INTERFACE ${HARMONID_YAML_A})
  # fmt's headers without its header-only mode, and its compiled part built once here.
  add_library(harmonid_fmt_compiled STATIC cmake/fmt.cpp)
  get_target_property(HARMONID_FMT_INCLUDES fmt::fmt-header-only INTERFACE_INCLUDE_DIRECTORIES)
  if(HARMONID_FMT_INCLUDES)
    target_include_directories(harmonid_fmt_compiled PUBLIC ${HARMONID_FMT_INCLUDES})
  endif()
  set_target_properties(harmonid_fmt_compiled PROPERTIES EXPORT_NAME fmt_compiled)
  target_link_libraries(harmonid_fmt INTERFACE harmonid_fmt_compiled)
  # Every C++ library is now in the program, so its runtime can be too (one copy of it);
  # not in programs that also load a shared C++ library (the benchmarks).
  set(HARMONID_RUNTIME_LINK_OPTIONS -static-libstdc++ -static-libgcc)
  set(HARMONID_PROGRAM_LINK_OPTIONS ${HARMONID_RUNTIME_LINK_OPTIONS})
  # The program (not the test suite) takes libc and libm in too: a fully static program
  # skips the dynamic loader, whose relocations and symbol binding were an eighth of a short
  # run's CPU time. Static PIE where it links: a plain static program registers its unwind
  # tables at start-up and sorts all of them on the first exception (3 ms for --help or an
  # input error), where a PIE finds them through its sorted header. Not with sanitizers,
  # whose runtimes are shared libraries.
  if(NOT HARMONID_SANITIZE AND NOT HARMONID_FUZZ)
    include(CheckCXXSourceRuns)
    set(HARMONID_STATIC_PROBE "#include <cmath>\n#include <cstdio>\n#include <string>\n\
int main(int c, char**) { try { if (c > 0) throw std::string(\"x\"); } catch (const std::string& s) {\n\
std::printf(\"%f %s\", std::sin(c), s.c_str()); } }")
    set(CMAKE_REQUIRED_LINK_OPTIONS -static-pie)
    check_cxx_source_runs("${HARMONID_STATIC_PROBE}" HARMONID_STATIC_PIE_RUNS)
    set(CMAKE_REQUIRED_LINK_OPTIONS -static)
    check_cxx_source_runs("${HARMONID_STATIC_PROBE}" HARMONID_STATIC_RUNS)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    if(HARMONID_STATIC_PIE_RUNS)
      set(HARMONID_PROGRAM_LINK_OPTIONS -static-pie)
    elseif(HARMONID_STATIC_RUNS)
      set(HARMONID_PROGRAM_LINK_OPTIONS -static)
    endif()
  endif()
else()
  set(HARMONID_PROGRAM_LINK_OPTIONS)
  target_link_libraries(harmonid_algebra INTERFACE PkgConfig::GINAC PkgConfig::CLN)
  target_link_libraries(harmonid_yaml INTERFACE yaml-cpp)
  target_link_libraries(harmonid_fmt INTERFACE fmt::fmt)
endif()
# An installed library built with sanitizers needs their runtimes in whatever links it.
if(HARMONID_SANITIZE)
  target_link_options(harmonid_algebra INTERFACE
                      $<INSTALL_INTERFACE:-fsanitize=${HARMONID_SANITIZE}>)
endif()

# The Python module (python/): pybind11 and Python's headers. Debian's /usr/bin/python3 unless
# a virtual environment is active or Python3_EXECUTABLE is given. Not in sanitizer or fuzzing
# builds by default: an instrumented extension needs the sanitizers' runtime preloaded into
# the interpreter.
# A build directory configured before the option had HARMONID_PYTHON as the tests' interpreter.
get_property(HARMONID_PYTHON_TYPE CACHE HARMONID_PYTHON PROPERTY TYPE)
if(HARMONID_PYTHON_TYPE STREQUAL "FILEPATH")
  unset(HARMONID_PYTHON CACHE)
endif()
if(NOT DEFINED HARMONID_PYTHON OR HARMONID_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED ENV{VIRTUAL_ENV} AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the module and its tests")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
endif()
set(HARMONID_PYTHON_DEFAULT OFF)
if(pybind11_FOUND AND NOT HARMONID_SANITIZE AND NOT HARMONID_FUZZ)
  set(HARMONID_PYTHON_DEFAULT ON)
endif()
option(HARMONID_PYTHON "Build the Python module harmonid (python/; default: when pybind11 is installed)"
       ${HARMONID_PYTHON_DEFAULT})
if(HARMONID_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "HARMONID_PYTHON needs pybind11 and Python 3 with its headers (Debian: pybind11-dev python3-dev)")
endif()
message(STATUS "harmonid: static dependencies ${HARMONID_STATIC_LINKED}, benchmarks ${HARMONID_BENCH}, "
               "Python module ${HARMONID_PYTHON}")

function(harmonid_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
  if(HARMONID_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# What no fuzz target links (the command's layer and program, the test suite) is compiled
# without the fuzzers' coverage instrumentation: the fuzz targets only need it in the layers
# they run.
function(harmonid_no_coverage target)
  if(HARMONID_FUZZ)
    target_compile_options(${target} PRIVATE -fno-sanitize=fuzzer-no-link)
  endif()
endfunction()

# The directory of the shipped models, for `harmonid models` and name look-up.
set(HARMONID_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")

# The installed package: the layers' libraries and headers, the program, the models and a
# CMake package (find_package(harmonid) gives harmonid::symbolic, harmonid::numeric,
# harmonid::reports). The program looks for its models in ../share/harmonid/models from its
# own directory (cli/common.cpp), so these two places are fixed, not GNUInstallDirs'.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(HARMONID_INSTALL_BINDIR bin)
set(HARMONID_INSTALL_MODELS_DIR share/harmonid/models)
set(HARMONID_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/harmonid)
set(HARMONID_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/harmonid)

# A layer's library as harmonid::<layer> and its headers as include/harmonid/<layer>/*.h.
function(harmonid_install_layer target layer)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
  install(TARGETS ${target} EXPORT harmonidTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${HARMONID_INSTALL_BINDIR})
  install(FILES ${ARGN} DESTINATION ${HARMONID_INSTALL_INCLUDEDIR}/${layer})
endfunction()

# The layers and the program are compiled as unity builds: batches of eight of a target's
# files in one compile, so that the heavy headers (GiNaC, Eigen, fmt, nlohmann-json) are
# parsed, and their templates instantiated and optimized, once per batch instead of once per
# file (docs/development.md has the figures). Names local to a file are unique across its
# layer for this. HARMONID_UNITY=OFF compiles file by file, which rebuilds less after a
# change to one file.
option(HARMONID_UNITY "Compile the layers in batches of files (unity build)" ON)
set(CMAKE_UNITY_BUILD ${HARMONID_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
add_subdirectory(symbolic)
add_subdirectory(numeric)
add_subdirectory(reports)
add_subdirectory(cli)
set(CMAKE_UNITY_BUILD OFF)
# The Python module is a shared library that links the layers' libraries, so their code is
# position-independent; without interposition of their own functions (GCC assumes it for
# -fPIC) they are compiled as for the program alone.
if(HARMONID_PYTHON)
  set_target_properties(harmonid_symbolic harmonid_numeric harmonid_reports PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(TARGET harmonid_fmt_compiled)
    set_target_properties(harmonid_fmt_compiled PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_property(TARGET harmonid_symbolic harmonid_numeric harmonid_reports APPEND PROPERTY
                 COMPILE_OPTIONS -fno-semantic-interposition)
  endif()
endif()

# The helper targets are part of what the layers link, so they are exported with them: with
# static dependencies their archives by absolute path (the package is used on the machine it
# was built on), otherwise the packages' targets, which harmonidConfig.cmake finds again.
set_target_properties(harmonid_algebra PROPERTIES EXPORT_NAME algebra)
set_target_properties(harmonid_yaml PROPERTIES EXPORT_NAME yaml)
set_target_properties(harmonid_fmt PROPERTIES EXPORT_NAME fmt)
install(TARGETS harmonid_algebra harmonid_yaml harmonid_fmt EXPORT harmonidTargets)
if(TARGET harmonid_fmt_compiled)
  install(TARGETS harmonid_fmt_compiled EXPORT harmonidTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
install(EXPORT harmonidTargets NAMESPACE harmonid:: DESTINATION ${HARMONID_INSTALL_CMAKEDIR})
set(HARMONID_STATIC_ARCHIVES)
if(HARMONID_STATIC_LINKED)
  set(HARMONID_STATIC_ARCHIVES ${HARMONID_GINAC_A} ${HARMONID_CLN_A} ${HARMONID_GMP_A}
                               ${HARMONID_YAML_A})
endif()
configure_package_config_file(cmake/harmonidConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/harmonidConfig.cmake
                              INSTALL_DESTINATION ${HARMONID_INSTALL_CMAKEDIR}
                              PATH_VARS HARMONID_INSTALL_INCLUDEDIR HARMONID_INSTALL_MODELS_DIR)
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/harmonidConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/harmonidConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/harmonidConfigVersion.cmake
        DESTINATION ${HARMONID_INSTALL_CMAKEDIR})
# Every shipped model with its programs (models/programs/) and truths (models/truth/).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${HARMONID_INSTALL_MODELS_DIR})

if(HARMONID_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): the module's tests are CTest tests too.
if(HARMONID_PYTHON)
  add_subdirectory(python)
endif()
if(HARMONID_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(HARMONID_FUZZ)
  add_subdirectory(fuzz)
endif()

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
option(HARMONID_BENCH "Build the benchmarks" OFF)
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

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.7)
pkg_check_modules(CLN REQUIRED IMPORTED_TARGET cln)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

function(harmonid_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
  if(HARMONID_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# The directory of the shipped models, for `harmonid models` and name look-up.
set(HARMONID_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")

add_subdirectory(symbolic)
add_subdirectory(numeric)
add_subdirectory(reports)
add_subdirectory(cli)

if(HARMONID_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HARMONID_BENCH)
  add_subdirectory(bench)
endif()
if(HARMONID_FUZZ)
  add_subdirectory(fuzz)
endif()

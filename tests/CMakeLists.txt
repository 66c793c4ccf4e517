find_package(Catch2 2 REQUIRED)
include(Catch)

# One test file per source file, mirroring the tree: tests/symbolic/harmonics.test.cpp
# tests symbolic/harmonics.cpp.
file(GLOB_RECURSE HARMONID_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
add_executable(harmonid_tests fixtures/models.cpp fixtures/command.cpp fixtures/design.cpp
  fixtures/report.cpp fixtures/simulate.cpp
  ${HARMONID_TEST_SOURCES})
target_include_directories(harmonid_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Catch2's main and implementation: Debian's compiled library (libCatch2WithMain.a) where the
# package has it, else compiled here from main.cpp (43 s of CPU in the sanitizer build).
if(TARGET Catch2::Catch2WithMain)
  target_link_libraries(harmonid_tests PRIVATE harmonid::cli_lib Catch2::Catch2WithMain)
else()
  target_sources(harmonid_tests PRIVATE main.cpp)
  set_source_files_properties(main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(harmonid_tests PRIVATE harmonid::cli_lib Catch2::Catch2)
endif()
target_link_options(harmonid_tests PRIVATE ${HARMONID_RUNTIME_LINK_OPTIONS})
target_compile_definitions(harmonid_tests PRIVATE
  HARMONID_TEST_MODELS="${PROJECT_SOURCE_DIR}/models"
  HARMONID_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  HARMONID_TEST_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  HARMONID_EXECUTABLE="$<TARGET_FILE:harmonid>")
add_dependencies(harmonid_tests harmonid)
harmonid_warnings(harmonid_tests)
# The test files' own code is set-up and assertions; the work they check runs in the layers,
# compiled as configured. So the test files are optimized lightly, with line tables only
# (enough for the file and line of a failure): half the compile time of -O2 -g
# (docs/development.md). Not below -O1: the linker keeps one copy of each template the tests
# and the layers both instantiate (Eigen's products), the tests' copy, so that the layers'
# work in the test program runs at the tests' level (at -O0 under the sanitizers, the seed's
# approximate Ds optimum took 8 times as long). CATCH_CONFIG_FAST_COMPILE drops the try block
# around each CHECK and REQUIRE (a fifth of the rest): an exception thrown inside one then ends
# its test case as a failure instead of failing that assertion alone. Only the assertion
# macros depend on it, not Catch2's compiled part, so the packaged main library serves.
target_compile_definitions(harmonid_tests PRIVATE CATCH_CONFIG_FAST_COMPILE)
if(NOT HARMONID_SANITIZE AND CMAKE_BUILD_TYPE MATCHES "^(RelWithDebInfo|Release|MinSizeRel)$")
  target_compile_options(harmonid_tests PRIVATE -O1 $<$<CONFIG:RelWithDebInfo>:-g1>)
endif()
# The test files compile in batches too (HARMONID_UNITY). Each file's code is in a namespace
# of its own, HARMONID_TEST_UNIT, whose name is unique per file in a unity build, so that the
# helpers of two files (many have a `param` or an `error_of`) do not meet.
if(HARMONID_UNITY)
  set_target_properties(harmonid_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8
                        UNITY_BUILD_UNIQUE_ID HARMONID_TEST_UNIT)
else()
  target_compile_definitions(harmonid_tests PRIVATE HARMONID_TEST_UNIT=test_unit)
endif()
# A fuzzing build instruments the libraries for the fuzzers' coverage; the test files need
# none of it.
harmonid_no_coverage(harmonid_tests)
catch_discover_tests(harmonid_tests)

# The benchmark inputs: the generated scaling family analyzes with every numeric check
# passed, and the sympy peer agrees with harmonid (bench/check.py).
# The system's interpreter first: python3-sympy and python3-yaml are Debian packages.
# (HARMONID_PYTHON3: HARMONID_PYTHON is the option of the Python module.)
find_program(HARMONID_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HARMONID_PYTHON3 NAMES python3)
if(HARMONID_PYTHON3)
  add_test(NAME bench.inputs
           COMMAND ${HARMONID_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/check.py $<TARGET_FILE:harmonid>
                   ${CMAKE_CURRENT_BINARY_DIR}/bench-models)
endif()

# Every command's output is the same from run to run, byte for byte: each run has its own
# address-space layout, and so its own order of GiNaC's terms, which must not reach the
# output (scripts/outputs.sh lists the commands: every shipped model's analysis as text, JSON
# and LaTeX, and verify, design, simulate, estimate and report examples).
add_test(NAME outputs.reproducible
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/same-outputs.sh $<TARGET_FILE:harmonid>
                 $<TARGET_FILE:harmonid> $<TARGET_FILE:harmonid>)
# Each run runs its commands two at a time (outputs.sh runs as many as there are cores).
# COST: CPU seconds, about, on the 2-core machine. A fresh build directory has no timings of
# earlier runs, and CTest starts the costliest tests first, so that the long ones do not
# run alone at the end while one core idles (CTest's own timings take over after a run).
# This one first of all: needing both cores, it would otherwise wait for the end.
set_tests_properties(outputs.reproducible PROPERTIES PROCESSORS 2 COST 50)
# The expectations of tests/models/new_geometries.test.cpp, derived from the physics in
# sympy without harmonid (tests/models/derivations/run_all.py asserts them).
if(HARMONID_PYTHON3)
  add_test(NAME models.derivations
           COMMAND ${HARMONID_PYTHON3} -B ${CMAKE_CURRENT_SOURCE_DIR}/models/derivations/run_all.py)
  # It runs none of harmonid's code, so a sanitizer build has nothing to check in it.
  set_tests_properties(models.derivations PROPERTIES LABELS without-harmonid COST 40)
endif()

# Every shipped model's report fits the page in both languages: no line, formula or table
# wider than the text by more than 3 pt (scripts/report-layout.sh typesets it and reads TeX's
# log). Typesetting is the same in a sanitizer build, whose run leaves these out (label
# layout). A model whose programs need a fixed angle's value gets it, as bench/shipped.py does,
# so that its optimal-programs section is typeset too.
set(HARMONID_LAYOUT_ARGS_strapdown-two-axis --fix A=90)
set(HARMONID_LAYOUT_ARGS_dtg-two-channel --fix A=90)
find_program(HARMONID_PDFLATEX pdflatex)
if(HARMONID_PDFLATEX)
  file(GLOB HARMONID_SHIPPED_MODELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/*.yaml)
  foreach(model ${HARMONID_SHIPPED_MODELS})
    get_filename_component(name ${model} NAME_WE)
    foreach(lang en ru)
      add_test(NAME report.layout.${name}.${lang}
               COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/report-layout.sh $<TARGET_FILE:harmonid> ${model} ${lang}
                       3 ${HARMONID_LAYOUT_ARGS_${name}})
      set_tests_properties(report.layout.${name}.${lang} PROPERTIES LABELS layout TIMEOUT 300 COST 4)
    endforeach()
  endforeach()
endif()

# The installed package works for a project of its own: scripts/consumer.sh installs this
# build into a scratch prefix and builds tests/consumer against it (find_package(harmonid),
# harmonid::numeric, the seed's rank 8 of 10), with this build's compiler and launcher. Not in
# fuzzing builds, whose libraries need libFuzzer's runtime in whatever links them.
# With the Python module, the installed module must import and analyze too.
if(NOT HARMONID_FUZZ)
  set(HARMONID_CONSUMER_PYTHON)
  if(HARMONID_PYTHON)
    set(HARMONID_CONSUMER_PYTHON --python "${Python3_EXECUTABLE}")
  endif()
  add_test(NAME consumer.find_package
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/consumer.sh
                   --config "$<CONFIG>" --compiler "${CMAKE_CXX_COMPILER}"
                   --launcher "${CMAKE_CXX_COMPILER_LAUNCHER}" --generator "${CMAKE_GENERATOR}"
                   ${HARMONID_CONSUMER_PYTHON}
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/consumer)
  set_tests_properties(consumer.find_package PROPERTIES TIMEOUT 300 COST 6)
endif()

# Google Benchmark of the in-process stages (stages.bench.cpp). The figures, the scaling
# family and the peer comparison come from bench/run.sh, which also times whole processes.
add_executable(harmonid_bench stages.bench.cpp)
target_link_libraries(harmonid_bench PRIVATE harmonid::reports benchmark::benchmark)
target_compile_definitions(harmonid_bench PRIVATE HARMONID_MODELS_DIR="${HARMONID_MODELS_DIR}")
harmonid_warnings(harmonid_bench)

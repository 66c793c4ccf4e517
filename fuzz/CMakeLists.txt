# libFuzzer targets (clang): harmonid_fuzz_model (model loader, YAML and expressions),
# harmonid_fuzz_program (program and data CSV reader), harmonid_fuzz_analyze (the whole
# analysis on small generated models). scripts/fuzz.sh builds and runs them.
foreach(target model program analyze)
  add_executable(harmonid_fuzz_${target} ${target}.cpp)
  target_link_libraries(harmonid_fuzz_${target} PRIVATE harmonid::reports)
  target_link_options(harmonid_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(harmonid_fuzz_${target} PRIVATE
    HARMONID_FUZZ_MODELS="${PROJECT_SOURCE_DIR}/models")
  harmonid_warnings(harmonid_fuzz_${target})
endforeach()

# One file per subcommand, listed; main.cpp is the executable's alone.
set(HARMONID_CLI_SOURCES
  analyze.cpp
  common.cpp
  design.cpp
  estimate.cpp
  models.cpp
  report.cpp
  simulate.cpp
  verify.cpp
)
add_library(harmonid_cli_lib ${HARMONID_CLI_SOURCES})
add_library(harmonid::cli_lib ALIAS harmonid_cli_lib)
target_link_libraries(harmonid_cli_lib PUBLIC harmonid::reports CLI11::CLI11 PRIVATE harmonid_fmt)
target_compile_definitions(harmonid_cli_lib PRIVATE HARMONID_MODELS_DIR="${HARMONID_MODELS_DIR}")
harmonid_warnings(harmonid_cli_lib)
harmonid_no_coverage(harmonid_cli_lib)

add_executable(harmonid main.cpp)
target_link_libraries(harmonid PRIVATE harmonid::cli_lib)
target_link_options(harmonid PRIVATE ${HARMONID_PROGRAM_LINK_OPTIONS})
harmonid_warnings(harmonid)
harmonid_no_coverage(harmonid)

# Exported as harmonid::harmonid, for projects that run the program.
install(TARGETS harmonid EXPORT harmonidTargets RUNTIME DESTINATION ${HARMONID_INSTALL_BINDIR})

add_library(harmonid_cli_lib
  analyze.cpp
  common.cpp
  models.cpp
)
add_library(harmonid::cli_lib ALIAS harmonid_cli_lib)
target_link_libraries(harmonid_cli_lib PUBLIC harmonid::reports CLI11::CLI11)
target_compile_definitions(harmonid_cli_lib PRIVATE HARMONID_MODELS_DIR="${HARMONID_MODELS_DIR}")
harmonid_warnings(harmonid_cli_lib)

add_executable(harmonid main.cpp)
target_link_libraries(harmonid PRIVATE harmonid::cli_lib)
harmonid_warnings(harmonid)

install(TARGETS harmonid RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION share/harmonid/models FILES_MATCHING PATTERN "*.yaml")

# One file per subcommand; main.cpp is the executable's alone.
file(GLOB HARMONID_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM HARMONID_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(harmonid_cli_lib ${HARMONID_CLI_SOURCES})
add_library(harmonid::cli_lib ALIAS harmonid_cli_lib)
target_link_libraries(harmonid_cli_lib PUBLIC harmonid::reports CLI11::CLI11 PRIVATE harmonid_fmt)
target_compile_definitions(harmonid_cli_lib PRIVATE HARMONID_MODELS_DIR="${HARMONID_MODELS_DIR}")
harmonid_warnings(harmonid_cli_lib)

add_executable(harmonid main.cpp)
target_link_libraries(harmonid PRIVATE harmonid::cli_lib)
target_link_options(harmonid PRIVATE ${HARMONID_PROGRAM_LINK_OPTIONS})
harmonid_warnings(harmonid)

install(TARGETS harmonid RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION share/harmonid/models FILES_MATCHING PATTERN "*.yaml")

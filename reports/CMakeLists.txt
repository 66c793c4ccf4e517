add_library(harmonid_reports
  format.cpp
  json.cpp
  output.cpp
  text.cpp
)
add_library(harmonid::reports ALIAS harmonid_reports)
target_link_libraries(harmonid_reports PUBLIC harmonid::numeric nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
harmonid_warnings(harmonid_reports)

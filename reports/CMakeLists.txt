# The layer's files, listed: a new file joins the target by being named here.
set(HARMONID_REPORTS_SOURCES
  design.cpp
  estimate.cpp
  format.cpp
  json.cpp
  language.cpp
  latex.cpp
  latex_math.cpp
  latex_programs.cpp
  latex_source.cpp
  output.cpp
  pdf.cpp
  simulate.cpp
  text.cpp
  verify.cpp
)
add_library(harmonid_reports ${HARMONID_REPORTS_SOURCES})
add_library(harmonid::reports ALIAS harmonid_reports)
target_link_libraries(harmonid_reports PUBLIC harmonid::numeric nlohmann_json::nlohmann_json PRIVATE harmonid_fmt)
harmonid_warnings(harmonid_reports)

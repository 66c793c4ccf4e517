# The layer's files, listed: a new file joins the target by being named here.
set(HARMONID_REPORTS_SOURCES
  checks.cpp
  claims.cpp
  design.cpp
  estimate.cpp
  format.cpp
  json.cpp
  language.cpp
  latex.cpp
  latex_math.cpp
  latex_references.cpp
  latex_programs.cpp
  latex_worked.cpp
  latex_source.cpp
  latex_stand.cpp
  output.cpp
  pdf.cpp
  plot.cpp
  report.cpp
  simulate.cpp
  text.cpp
  verify.cpp
  notes.cpp
)
set(HARMONID_REPORTS_HEADERS
  checks.h
  claims.h
  design.h
  estimate.h
  format.h
  json.h
  language.h
  latex.h
  latex_references.h
  latex_math.h
  latex_programs.h
  latex_worked.h
  latex_source.h
  latex_stand.h
  notes.h
  output.h
  pdf.h
  plot.h
  report.h
  simulate.h
  text.h
  verify.h
)
add_library(harmonid_reports ${HARMONID_REPORTS_SOURCES} ${HARMONID_REPORTS_HEADERS})
add_library(harmonid::reports ALIAS harmonid_reports)
target_link_libraries(harmonid_reports PUBLIC harmonid::numeric nlohmann_json::nlohmann_json PRIVATE harmonid_fmt)
harmonid_warnings(harmonid_reports)
harmonid_install_layer(harmonid_reports reports ${HARMONID_REPORTS_HEADERS})

# The layer's files, listed: a new file joins the target by being named here, and a stray
# file in the directory changes nothing.
set(HARMONID_NUMERIC_SOURCES
  aliasing.cpp
  approximate.cpp
  candidates.cpp
  continuum.cpp
  checks.cpp
  claims.cpp
  criteria.cpp
  design.cpp
  design_setup.cpp
  design_study.cpp
  estimate.cpp
  evaluator.cpp
  fixed_angles.cpp
  least_squares.cpp
  linearization.cpp
  parallel.cpp
  positions.cpp
  program.cpp
  rank.cpp
  report_study.cpp
  simulate.cpp
  truth.cpp
  worked_calibration.cpp
  verify.cpp
)
set(HARMONID_NUMERIC_HEADERS
  aliasing.h
  approximate.h
  candidates.h
  continuum.h
  checks.h
  claims.h
  criteria.h
  design.h
  estimate.h
  evaluator.h
  fixed_angles.h
  least_squares.h
  linearization.h
  numbers.h
  parallel.h
  positions.h
  program.h
  rank.h
  report_study.h
  simulate.h
  truth.h
  worked_calibration.h
  verify.h
)
add_library(harmonid_numeric ${HARMONID_NUMERIC_SOURCES} ${HARMONID_NUMERIC_HEADERS})
add_library(harmonid::numeric ALIAS harmonid_numeric)
# Threads: the searches of a study run side by side (parallel.h).
find_package(Threads REQUIRED)
target_link_libraries(harmonid_numeric PUBLIC harmonid::symbolic Eigen3::Eigen Threads::Threads
                      PRIVATE harmonid_fmt harmonid_yaml)
harmonid_warnings(harmonid_numeric)
harmonid_install_layer(harmonid_numeric numeric ${HARMONID_NUMERIC_HEADERS})

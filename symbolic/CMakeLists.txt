set(HARMONID_SYMBOLIC_SOURCES
  analysis.cpp
  canonical.cpp
  circle_zeros.cpp
  coefficient_field.cpp
  decomposition.cpp
  errors.cpp
  expression.cpp
  gramian.cpp
  grid_conditions.cpp
  harmonics.cpp
  identifiability.cpp
  invariance.cpp
  linear_algebra.cpp
  linearize.cpp
  model.cpp
  model_file.cpp
  printing.cpp
  problem.cpp
  regressors.cpp
  vector_algebra.cpp
)
set(HARMONID_SYMBOLIC_HEADERS
  analysis.h
  canonical.h
  circle_zeros.h
  claim.h
  coefficient_field.h
  decomposition.h
  errors.h
  expression.h
  gramian.h
  grid_conditions.h
  harmonics.h
  identifiability.h
  invariance.h
  linear_algebra.h
  linearize.h
  model.h
  model_file.h
  note.h
  plural.h
  printing.h
  problem.h
  random.h
  regressors.h
  vector_algebra.h
)
add_library(harmonid_symbolic ${HARMONID_SYMBOLIC_SOURCES} ${HARMONID_SYMBOLIC_HEADERS})
add_library(harmonid::symbolic ALIAS harmonid_symbolic)
# Headers are included by layer ("symbolic/analysis.h"): from the source tree in the build,
# from include/harmonid once installed.
target_include_directories(harmonid_symbolic PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${HARMONID_INSTALL_INCLUDEDIR}>)
target_link_libraries(harmonid_symbolic PUBLIC harmonid_algebra PRIVATE harmonid_yaml Eigen3::Eigen)
harmonid_warnings(harmonid_symbolic)
harmonid_install_layer(harmonid_symbolic symbolic ${HARMONID_SYMBOLIC_HEADERS})

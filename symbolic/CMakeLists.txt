add_library(harmonid_symbolic
  analysis.cpp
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
add_library(harmonid::symbolic ALIAS harmonid_symbolic)
target_include_directories(harmonid_symbolic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(harmonid_symbolic PUBLIC harmonid_algebra PRIVATE harmonid_yaml)
harmonid_warnings(harmonid_symbolic)

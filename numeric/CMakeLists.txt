add_library(harmonid_numeric
  checks.cpp
  evaluator.cpp
  rank.cpp
)
add_library(harmonid::numeric ALIAS harmonid_numeric)
target_link_libraries(harmonid_numeric PUBLIC harmonid::symbolic Eigen3::Eigen PRIVATE fmt::fmt)
harmonid_warnings(harmonid_numeric)

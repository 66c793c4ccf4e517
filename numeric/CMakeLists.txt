# Every source of the layer; a new file joins the target by being here.
file(GLOB HARMONID_NUMERIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(harmonid_numeric ${HARMONID_NUMERIC_SOURCES})
add_library(harmonid::numeric ALIAS harmonid_numeric)
target_link_libraries(harmonid_numeric PUBLIC harmonid::symbolic Eigen3::Eigen PRIVATE harmonid_fmt harmonid_yaml)
harmonid_warnings(harmonid_numeric)

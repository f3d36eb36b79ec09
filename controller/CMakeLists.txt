file(GLOB_RECURSE LF_CONTROLLER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(lf_controller STATIC ${LF_CONTROLLER_SOURCES})
target_include_directories(lf_controller PUBLIC include)
target_link_libraries(lf_controller PUBLIC Eigen3::Eigen)

file(GLOB_RECURSE LF_SIM_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(lf_sim STATIC ${LF_SIM_SOURCES})
target_include_directories(lf_sim PUBLIC include)
target_link_libraries(lf_sim PUBLIC lf_controller Eigen3::Eigen yaml-cpp OpenCV::parts
                      PRIVATE PkgConfig::SPNG)

# Real devices. Protocol codecs and drivers arrive with hardware mode; the library exists now so
# that app/ links against the same target layout it will have then.
file(GLOB_RECURSE LF_HW_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(lf_hw STATIC ${LF_HW_SOURCES})
target_include_directories(lf_hw PUBLIC include)
target_link_libraries(lf_hw PUBLIC lf_controller)

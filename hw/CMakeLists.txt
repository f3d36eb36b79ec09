# Real devices: serial transport, protocol codecs, drivers and emulators.
file(GLOB_RECURSE LF_HW_SOURCES CONFIGURE_DEPENDS src/*.cpp)
# The Aravis camera backend is compiled only with LF_WITH_ARAVIS (it needs libaravis).
list(FILTER LF_HW_SOURCES EXCLUDE REGEX "/aravis_[^/]*\\.cpp$")
add_library(lf_hw STATIC ${LF_HW_SOURCES})
target_include_directories(lf_hw PUBLIC include)
target_link_libraries(lf_hw PUBLIC lf_controller)
if(LF_WITH_ARAVIS)
  target_sources(lf_hw PRIVATE src/aravis_line_camera.cpp)
  target_link_libraries(lf_hw PRIVATE PkgConfig::ARAVIS)
  target_compile_definitions(lf_hw PUBLIC LF_WITH_ARAVIS=1)
else()
  target_compile_definitions(lf_hw PUBLIC LF_WITH_ARAVIS=0)
endif()

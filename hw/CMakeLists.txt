# Real devices: serial transport, protocol codecs, drivers and emulators. Until they exist the
# library is header-only (an interface target), so app/ already links the layout it will have.
file(GLOB_RECURSE LF_HW_SOURCES CONFIGURE_DEPENDS src/*.cpp)
if(LF_HW_SOURCES)
  add_library(lf_hw STATIC ${LF_HW_SOURCES})
  target_include_directories(lf_hw PUBLIC include)
  target_link_libraries(lf_hw PUBLIC lf_controller)
else()
  add_library(lf_hw INTERFACE)
  target_include_directories(lf_hw INTERFACE include)
  target_link_libraries(lf_hw INTERFACE lf_controller)
endif()

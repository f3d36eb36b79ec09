file(READ ${PROJECT_SOURCE_DIR}/scenes/lego.yaml LF_LEGO_YAML)
configure_file(embedded_scene.h.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scene.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/lego.yaml)

file(GLOB LF_APP_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(linefocus ${LF_APP_SOURCES})
target_include_directories(linefocus PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
# Command-line parsing (Debian: libcli11-dev, header-only).
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(linefocus PRIVATE lf_sim yaml-cpp CLI11::CLI11)
# --plots runs the Python scripts from the source tree.
target_compile_definitions(linefocus PRIVATE LF_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
if(LF_BUILD_HW)
  target_link_libraries(linefocus PRIVATE lf_hw)
  # `linefocus rig`: hardware mode and the emulated rig (the one place sim and hw meet).
  file(GLOB LF_APP_RIG_SOURCES CONFIGURE_DEPENDS rig/*.cpp)
  target_sources(linefocus PRIVATE ${LF_APP_RIG_SOURCES})
  target_include_directories(linefocus PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/rig)
  target_compile_definitions(linefocus PRIVATE LF_WITH_RIG=1)
endif()
target_compile_definitions(linefocus PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The cube's header records the version that wrote it.
target_compile_definitions(linefocus PRIVATE LF_VERSION="${PROJECT_VERSION}")

# lf_controller_core: the contract (lf/io) and the algorithm (lf/core), pure C++ and Eigen only:
# nothing here may link or include a clock, thread, RNG, file or OpenCV (checked by
# tests/purity/check_controller_purity.cmake).
file(GLOB_RECURSE LF_CONTROLLER_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(lf_controller_core STATIC ${LF_CONTROLLER_CORE_SOURCES} src/io_strings.cpp
                                       src/io_scan_events.cpp)
target_include_directories(lf_controller_core PUBLIC include)
target_link_libraries(lf_controller_core PUBLIC Eigen3::Eigen)

# lf_controller: the core plus what runs it and records it, the Session and replay (lf/runtime) and
# the event log and cube writers (lf/log), the only controller code that touches files.
file(GLOB_RECURSE LF_CONTROLLER_RUNTIME_SOURCES CONFIGURE_DEPENDS src/runtime/*.cpp src/log/*.cpp)
add_library(lf_controller STATIC ${LF_CONTROLLER_RUNTIME_SOURCES})
# nlohmann-json (header only) reads and writes the event log; it is not the core's.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(lf_controller PUBLIC lf_controller_core PRIVATE nlohmann_json::nlohmann_json)

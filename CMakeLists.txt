cmake_minimum_required(VERSION 3.25)
project(linefocus VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LF_BUILD_TESTS "Build the test suite" ON)
option(LF_BUILD_BENCH "Build the benchmarks" ON)
option(LF_BUILD_HW "Build the hardware library" ON)
# GenICam cameras through Aravis (Debian: libaravis-dev). On by default where pkg-config finds it.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ARAVIS QUIET IMPORTED_TARGET aravis-0.8)
endif()
option(LF_WITH_ARAVIS "Build the Aravis (GenICam) camera backend in lf_hw" ${ARAVIS_FOUND})
if(LF_WITH_ARAVIS AND NOT ARAVIS_FOUND)
  message(FATAL_ERROR "LF_WITH_ARAVIS is ON but pkg-config cannot find aravis-0.8 "
                      "(apt-get install libaravis-dev libusb-1.0-0-dev zlib1g-dev)")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCVParts REQUIRED)
# PNG files (libspng-dev): written by the program, read for height images.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)

add_subdirectory(controller)
add_subdirectory(sim)
if(LF_BUILD_HW)
  add_subdirectory(hw)
endif()
add_subdirectory(app)

if(LF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(LF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

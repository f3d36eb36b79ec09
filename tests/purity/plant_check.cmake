# The purity check must be able to fail: on a copy of the controller with `#include <chrono>`
# planted in one core source, it has to report that file and line.
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P plant_check.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(COPY "${SOURCE_DIR}/controller" DESTINATION "${WORK_DIR}")
set(target "${WORK_DIR}/controller/src/core/line_fit.cpp")
file(READ "${target}" text)
file(WRITE "${target}" "#include <chrono>\n${text}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${WORK_DIR} -P "${CMAKE_CURRENT_LIST_DIR}/check_controller_purity.cmake"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE "${WORK_DIR}")
if(result EQUAL 0)
  message(FATAL_ERROR "the purity check passed a core file that includes <chrono>")
endif()
if(NOT err MATCHES "controller/src/core/line_fit.cpp:1: includes <chrono>")
  message(FATAL_ERROR "the purity check failed but did not name the planted line:\n${err}")
endif()
message(STATUS "the purity check names the planted include: line_fit.cpp:1")

# The README path check must be able to fail: on a copy of the README that names a script and a
# docs page the repository does not have, it has to report both, with their line.
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -P plant_readme_path.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(READ "${SOURCE_DIR}/README.md" text)
string(REGEX MATCHALL "\n" newlines "${text}")
list(LENGTH newlines lines)
math(EXPR planted_line "${lines} + 2")
set(copy "${WORK_DIR}/README.md")
file(WRITE "${copy}" "${text}\nRun `scripts/no_such_script.sh`, then read `docs/no-such-page.md`.\n")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${SOURCE_DIR} -DDOCUMENTS=${copy}
          -P "${CMAKE_CURRENT_LIST_DIR}/check_readme_paths.cmake"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE "${WORK_DIR}")
if(result EQUAL 0)
  message(FATAL_ERROR "the README path check passed a README naming scripts/no_such_script.sh")
endif()
foreach(planted scripts/no_such_script.sh docs/no-such-page.md)
  if(NOT err MATCHES "README.md:${planted_line}: ${planted}")
    message(FATAL_ERROR "the README path check failed but did not name ${planted} on line "
                        "${planted_line}:\n${err}")
  endif()
endforeach()
message(STATUS "the README path check names the planted paths on line ${planted_line}")

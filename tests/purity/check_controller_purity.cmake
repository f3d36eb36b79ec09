# The controller's contract (lf/io) and algorithm (lf/core) are pure: no clock, thread, RNG, file
# or OpenCV (docs/architecture.md, "The split").
# Clocks and files live in controller/src/runtime and controller/src/log; randomness in sim/.
#   cmake -DSOURCE_DIR=<repo> -P check_controller_purity.cmake
# Fails, naming file and line, on a forbidden header or call. std::chrono's duration types are the
# contract's time (lf/io/time.h), so <chrono> is allowed there and nowhere else.
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "check_controller_purity: pass -DSOURCE_DIR=<repository root>")
endif()
file(GLOB_RECURSE files
  "${SOURCE_DIR}/controller/include/lf/core/*"
  "${SOURCE_DIR}/controller/include/lf/io/*"
  "${SOURCE_DIR}/controller/src/core/*"
  "${SOURCE_DIR}/controller/src/io_strings.cpp")
list(LENGTH files count)
if(count LESS 40)
  message(FATAL_ERROR "check_controller_purity: only ${count} files found under ${SOURCE_DIR}/controller")
endif()
set(forbidden_headers
  "chrono|ctime|time\\.h|thread|mutex|shared_mutex|condition_variable|future|atomic|semaphore|"
  "random|fstream|filesystem|stdio_ext\\.h|unistd\\.h|fcntl\\.h|sys/.*|pthread\\.h|"
  "opencv2/.*|opencv/.*")
string(JOIN "" forbidden_headers ${forbidden_headers})
# Calls that reach a clock, a file or a random source whatever header brought them in.
set(forbidden_calls
  "steady_clock|system_clock|high_resolution_clock|file_clock|std::time\\(|clock_gettime|"
  "gettimeofday|std::rand\\(|srand\\(|random_device|mt19937|default_random_engine|fopen\\(|"
  "std::this_thread|std::thread|std::async|getenv\\(")
string(JOIN "" forbidden_calls ${forbidden_calls})
set(violations "")
foreach(f IN LISTS files)
  file(STRINGS "${f}" lines)
  set(n 0)
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    string(REGEX REPLACE "//.*$" "" code "${line}")
    if(code MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"](${forbidden_headers})[>\"]")
      set(header "${CMAKE_MATCH_1}")
      if(NOT (rel STREQUAL "controller/include/lf/io/time.h" AND header STREQUAL "chrono"))
        list(APPEND violations "${rel}:${n}: includes <${header}>")
      endif()
    elseif(code MATCHES "(${forbidden_calls})")
      list(APPEND violations "${rel}:${n}: uses ${CMAKE_MATCH_1}")
    endif()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n" text)
  message(FATAL_ERROR "controller/core and controller/io must stay pure (no clock, thread, RNG, "
                      "file or OpenCV):\n${text}")
endif()
message(STATUS "controller purity: ${count} files checked, none reaches a clock, thread, RNG, file or OpenCV")

file(GLOB LF_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
foreach(src ${LF_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lf_sim benchmark::benchmark_main)
  # The controller calibrated for the twin, as the tests have it (tests/support/sim_run.h).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LF_LINEFOCUS_BIN="$<TARGET_FILE:linefocus>")
endforeach()
add_dependencies(bench_startup linefocus)

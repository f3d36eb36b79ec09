include(GoogleTest)
# One executable per area. Tests find scenes and data through LF_SOURCE_DIR.
# Areas link the simulator; the hw area links the hardware library instead (no target but app/
# links both).
function(lf_add_test_area name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${ARGN})
  if(name STREQUAL "hw")
    target_link_libraries(${name} PRIVATE lf_hw GTest::gtest_main)
  elseif(name STREQUAL "rig")
    # Drives the linefocus binary (the emulated rig needs both sim and hw, which only app/ links),
    # and reads its run folders with the hardware library.
    target_link_libraries(${name} PRIVATE lf_hw GTest::gtest_main)
    add_dependencies(${name} linefocus)
    target_compile_definitions(${name} PRIVATE LF_LINEFOCUS_BIN="$<TARGET_FILE:linefocus>"
      LF_WITH_ARAVIS=$<BOOL:${LF_WITH_ARAVIS}>)
  else()
    target_link_libraries(${name} PRIVATE lf_sim OpenCV::imgcodecs GTest::gtest_main)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE LF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # The emulated rig runs on the wall clock, its stages answering in real time: those tests run
  # alone, so that another test's load does not change what the controller saw and did.
  set(serial FALSE)
  if(name STREQUAL "rig")
    set(serial TRUE)
  endif()
  # Names start with the area ("fidelity.Fidelity.F1..."), so "ctest -R fidelity" selects one.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}."
    PROPERTIES LABELS ${name} RUN_SERIAL ${serial})
endfunction()
file(GLOB LF_TEST_SUPPORT CONFIGURE_DEPENDS support/*.cpp)
lf_add_test_area(unit unit ${LF_TEST_SUPPORT})
lf_add_test_area(integration integration ${LF_TEST_SUPPORT})
lf_add_test_area(fidelity fidelity ${LF_TEST_SUPPORT})
lf_add_test_area(replay replay ${LF_TEST_SUPPORT})
if(LF_BUILD_HW)
  lf_add_test_area(hw hw)
  lf_add_test_area(rig rig)
endif()

# An independent ENVI reader opens a simulated cube (skipped where python3-spectral is missing).
add_test(NAME envi_cube_opens_in_spectral
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_envi_spectral.py
          $<TARGET_FILE:linefocus> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-work/spectral)
set_tests_properties(envi_cube_opens_in_spectral PROPERTIES SKIP_RETURN_CODE 77 LABELS integration)

# scan --plots and compare --plots leave real PNGs (skipped where python3-matplotlib is missing).
add_test(NAME plots_from_fresh_runs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_plots.py
          $<TARGET_FILE:linefocus> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-work/plots)
set_tests_properties(plots_from_fresh_runs PROPERTIES SKIP_RETURN_CODE 77 LABELS integration)

# The figures' titles give metrics.yaml's figures (a pause-and-adjust run, whose paused lines
# they once counted) and the controller's own name (oracle-lookahead).
add_test(NAME plot_titles_match_metrics
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_plot_titles.py
          $<TARGET_FILE:linefocus> ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-work/plot-titles)
set_tests_properties(plot_titles_match_metrics PROPERTIES SKIP_RETURN_CODE 77 LABELS integration)

# Regression runs against the checked-in baseline (ctest -L regression).
add_test(NAME regression COMMAND $<TARGET_FILE:linefocus> regress)
set_tests_properties(regression PROPERTIES LABELS regression)

# controller/core and controller/io stay pure (no clock, thread, RNG, file or OpenCV), and the
# check that says so fails on a planted #include <chrono>.
add_test(NAME unit.ControllerPurity
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/purity/check_controller_purity.cmake)
add_test(NAME unit.ControllerPurityCheckFailsOnAPlantedClock
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/test-work/purity-plant
          -P ${CMAKE_CURRENT_SOURCE_DIR}/purity/plant_check.cmake)
set_tests_properties(unit.ControllerPurity unit.ControllerPurityCheckFailsOnAPlantedClock
  PROPERTIES LABELS unit)

# Every script in scripts/ takes --help, exits 0 and says what it does.
add_test(NAME unit.ScriptsTakeHelp
  COMMAND ${CMAKE_COMMAND} -DSCRIPTS_DIR=${PROJECT_SOURCE_DIR}/scripts
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_scripts_help.cmake)
set_tests_properties(unit.ScriptsTakeHelp PROPERTIES LABELS unit)

# Every repository path the README and the first docs pages name exists, and the check that says
# so fails on a README naming a script and a page that do not.
add_test(NAME unit.ReadmePathsExist
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DDOCUMENTS=README.md,docs/README.md,docs/architecture.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme_paths.cmake)
add_test(NAME unit.ReadmePathCheckFailsOnABogusPath
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/test-work/readme-plant
          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/plant_readme_path.cmake)
set_tests_properties(unit.ReadmePathsExist unit.ReadmePathCheckFailsOnABogusPath
  PROPERTIES LABELS unit)

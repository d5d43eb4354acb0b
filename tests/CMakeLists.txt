# Tests mirror the source tree: tests/<layer>/*_test.cpp become one GoogleTest binary per layer.
find_package(GTest REQUIRED)
include(GoogleTest)

function(starling_test_layer layer)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${layer} ${srcs})
  target_compile_options(test_${layer} PRIVATE ${STARLING_WARNINGS})
  target_link_libraries(test_${layer} PRIVATE ${ARGN} GTest::gtest_main Threads::Threads)
  target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${layer} PRIVATE
    STARLING_SOURCE_DIR="${STARLING_SOURCE_DIR}"
    STARLING_BINARY="$<TARGET_FILE:starling>")
  add_dependencies(test_${layer} starling)
  # Each SUMO-backed test runs in its own process: libsumo holds one simulation per process.
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 300)
endfunction()

starling_test_layer(core starling_core)
starling_test_layer(geom starling_geom)
starling_test_layer(sim starling_scenario)
starling_test_layer(scenario starling_scenario)
starling_test_layer(env starling_env starling_drivers)
starling_test_layer(drivers starling_drivers)
starling_test_layer(detect starling_detect)
starling_test_layer(attack starling_attack)
starling_test_layer(seam starling_seam starling_drivers)
starling_test_layer(store starling_store)
starling_test_layer(sweep starling_sweep)
# The store tests read the database back with raw SQL.
if(TARGET test_store)
  target_link_libraries(test_store PRIVATE SQLite::SQLite3)
endif()
# The report tests check the statistics against scipy through /usr/bin/python3.
starling_test_layer(report starling_report)
starling_test_layer(cli starling_core)
# The CLI tests run the real binary and read its database back with raw SQL.
if(TARGET test_cli)
  target_link_libraries(test_cli PRIVATE SQLite::SQLite3)
  # train_runs_test drives `starling train` / `eval`, which only a LibTorch build has.
  if(STARLING_WITH_TORCH)
    target_compile_definitions(test_cli PRIVATE STARLING_CLI_TRAIN=1)
  endif()
endif()
if(STARLING_WITH_TORCH)
  # Test support of the learning layer, outside the production library: plain-C++ probes into
  # its LibTorch code and the autograd reference of the update's gradients (support/learn_probe.hpp).
  find_package(Torch REQUIRED)
  add_library(starling_learn_probe STATIC support/learn_probe.cpp)
  target_compile_options(starling_learn_probe PRIVATE ${STARLING_WARNINGS})
  target_include_directories(starling_learn_probe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(starling_learn_probe SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
  target_link_libraries(starling_learn_probe PUBLIC starling_learn PRIVATE ${TORCH_LIBRARIES})
  starling_test_layer(learn starling_learn starling_learn_probe)
endif()

# Committed scenario nets must equal a fresh netconvert build of their plain-XML sources.
foreach(s intersection roundabout bottleneck grid)
  add_test(NAME scenario_net_rebuild_${s}
    COMMAND ${STARLING_SOURCE_DIR}/tools/check_net_rebuild.sh ${STARLING_SOURCE_DIR}/sumo_scenarios/${s})
endforeach()

# The Python API (python/): pytest under Debian's /usr/bin/python3, one ctest test per file (libsumo
# holds one simulation per process), against the package built into <build>/python.
if(STARLING_BUILD_PYTHON)
  add_executable(starling_obs_dump python/obs_dump.cpp)
  target_compile_options(starling_obs_dump PRIVATE ${STARLING_WARNINGS})
  target_link_libraries(starling_obs_dump PRIVATE starling_seam)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
             COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "SUMO_HOME=/usr/share/sumo;PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;STARLING_SOURCE_DIR=${STARLING_SOURCE_DIR};STARLING_OBS_DUMP=$<TARGET_FILE:starling_obs_dump>;STARLING_BINARY=$<TARGET_FILE:starling>")
  endforeach()
endif()

# A real single-node Slurm (munge, slurmctld, slurmd on localhost) runs the smoke grid as a job
# array, then a cancelled and resubmitted one (docs/sweeps.md). Skips (77) where it cannot come up.
add_test(NAME slurm_single_node COMMAND ${STARLING_SOURCE_DIR}/tools/slurm_test.sh $<TARGET_FILE:starling>)
set_tests_properties(slurm_single_node PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
  ENVIRONMENT "SUMO_HOME=/usr/share/sumo")

# tools/study_part.sh and tools/study_report.sh refuse bad arguments before building or writing
# anything (a clone of this checkout whose tagged tools/build.sh is a stub).
add_test(NAME study_scripts_args COMMAND ${STARLING_SOURCE_DIR}/tests/tools/study_scripts_test.sh ${STARLING_SOURCE_DIR})
set_tests_properties(study_scripts_args PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# tools/detect_checkpoints.sh on one trained and evaluated run of the smoke grid: evaluated again
# with trajectories under its sweep's eval settings, scored by both detectors, skipped when done.
add_test(NAME detect_checkpoints COMMAND ${STARLING_SOURCE_DIR}/tests/tools/detect_checkpoints_test.sh
  $<TARGET_FILE:starling> ${STARLING_SOURCE_DIR})
set_tests_properties(detect_checkpoints PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "SUMO_HOME=/usr/share/sumo")

# tools/out_anatomy.py's drivable area against the environment's out decisions (random drivers on
# the roundabout, one env episode).
add_test(NAME out_anatomy COMMAND ${STARLING_SOURCE_DIR}/tests/tools/out_anatomy_test.sh
  $<TARGET_FILE:starling> ${STARLING_SOURCE_DIR})
set_tests_properties(out_anatomy PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "SUMO_HOME=/usr/share/sumo")

# The HTML report of the study's committed parts, opened in headless Chromium: every figure drawn,
# no script or console error, no page wider than the window, the headline first (docs/report.md).
add_test(NAME report_in_browser COMMAND ${STARLING_SOURCE_DIR}/tests/tools/report_browser_test.sh
  $<TARGET_FILE:starling> ${STARLING_SOURCE_DIR})
set_tests_properties(report_in_browser PROPERTIES TIMEOUT 300)

# flipnet-latency: unit tests of its parts and end-to-end runs of the binary (test_latency,
# Catch2, named latency.*), bad command lines (latency_cli.*), and the --can probe against a
# real flipnet-ecu on the vcan bench (hil.latency_*, label hil).
if(NOT TARGET flipnet-latency)
  return()
endif()

add_executable(test_latency
  test_statistics_match_hand_computed_values.cc
  test_histogram_bins_and_overflow.cc
  test_counters_see_faults_and_heap_calls.cc
  test_inputs_and_sensor_frames.cc
  test_reset_markers_start_episodes.cc
  test_svg_is_well_formed.cc
  test_end_to_end_on_small_model.cc
)
add_dependencies(test_latency flipnet-latency)
target_compile_options(test_latency PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_latency PRIVATE ${FLIPNET_TEST_DEFINITIONS}
  FLIPNET_LATENCY_COMMAND="${FLIPNET_ON_TARGET_SHELL} $<TARGET_FILE:flipnet-latency>"
  FLIPNET_LATENCY_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs"
  FLIPNET_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(test_latency PRIVATE flipnet_latency flipnet_minimal_xml
  nlohmann_json::nlohmann_json flipnet_catch_main)
catch_discover_tests(test_latency TEST_PREFIX "latency.")

flipnet_target_command(latency_command flipnet-latency)
add_test(NAME latency_cli.bad_arguments_are_refused_by_name
  COMMAND ${CMAKE_COMMAND} -DLATENCY=${latency_command} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad_arguments
    -P ${CMAKE_CURRENT_SOURCE_DIR}/latency_cli_bad_arguments.cmake)

# ASan cannot run in UML (docs/can-bench.md): the HIL test is in the plain host build only.
if(FLIPNET_SANITIZE OR CMAKE_CROSSCOMPILING OR NOT TARGET flipnet-ecu)
  return()
endif()
# Two boots: the ECU started first, and the ECU started only once the probe's first trigger frame
# is on the bus (its first timeout cycle then falls inside the probe's first exchange).
set(latency_hil_tests
  ecu-first:hil.latency_can_probe_measures_flipnet_ecu_triggered
  probe-first:hil.latency_can_probe_started_before_the_ecu_counts_only_triggered_answers)
foreach(entry ${latency_hil_tests})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 order)
  list(GET parts 1 name)
  add_test(NAME ${name}
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/can-bench.sh --timeout 150 -- /usr/bin/python3
      ${CMAKE_CURRENT_SOURCE_DIR}/latency_hil.py --latency $<TARGET_FILE:flipnet-latency>
      --ecu $<TARGET_FILE:flipnet-ecu> --model ${PROJECT_SOURCE_DIR}/models/lane-keeping/flipnet.flip
      --order ${order} --work ${CMAKE_CURRENT_BINARY_DIR}/hil/${order})
  set_tests_properties(${name} PROPERTIES LABELS hil SKIP_RETURN_CODE 77 TIMEOUT 170
    RUN_SERIAL TRUE)
endforeach()

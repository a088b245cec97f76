# flipnet-ecu's command line: every bad value refused by name before anything runs (no CAN
# needed; the loop itself is tested in tests/control and on the bus in tests/hil).
if(NOT TARGET flipnet-ecu OR NOT FLIPNET_CONTROL_TEST_BLOBS)
  return()
endif()
flipnet_target_command(ecu_command flipnet-ecu)
add_test(NAME ecu_cli.bad_arguments_are_refused_by_name
  COMMAND ${CMAKE_COMMAND} -DECU=${ecu_command}
    -DBLOBS=${FLIPNET_CONTROL_TEST_BLOBS} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad_arguments
    -P ${CMAKE_CURRENT_SOURCE_DIR}/ecu_cli_bad_arguments.cmake)

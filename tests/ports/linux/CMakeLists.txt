# The Linux port's unit tests (ports/linux/): what needs no CAN interface, so they run in every
# build, the sanitizer build and the cross builds under the emulator included. The port on a real
# kernel CAN stack is tests/hil.
add_executable(test_port_linux
  test_bus_state_decoder.cc
  test_can_id_filters.cc
  test_kernel_frame_conversion.cc
  test_loaded_policy_checks_before_running.cc
  test_port_errors_name_the_interface.cc
  test_realtime_to_monotonic.cc
)
target_compile_options(test_port_linux PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_port_linux PRIVATE ${FLIPNET_TEST_DEFINITIONS}
  FLIPNET_PORT_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(test_port_linux PRIVATE flipnet_port_linux flipnet_catch_main)
catch_discover_tests(test_port_linux TEST_PREFIX "port_linux.")

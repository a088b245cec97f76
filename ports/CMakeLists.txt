# Everything that touches an operating system. runtime/ never depends on this.
add_library(flipnet_port_linux STATIC
  linux/loaded_policy.cc
  linux/can_port_error.cc
  linux/can_id_filters.cc
  linux/can_bus_state.cc
  linux/can_kernel_frame.cc
  linux/can_socket_open.cc
  linux/can_socket_io.cc
  linux/can_socket_transport.cc
  linux/stop_signal.cc
  linux/realtime_setup.cc
  linux/loop_driver.cc
)
target_include_directories(flipnet_port_linux PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_port_linux PRIVATE ${FLIPNET_WARNINGS} -fno-exceptions -fno-rtti)
target_link_libraries(flipnet_port_linux PUBLIC flipnet_control flipnet_runtime)

# The heap call counter interposes malloc and friends (or uses ASan's hooks): only what measures
# heap use links it (flipnet-latency and the tests), never the firmware. Exceptions on: its
# operator new throws std::bad_alloc as the standard one does.
add_library(flipnet_heap_call_counter STATIC linux/heap_call_counter.cc)
target_include_directories(flipnet_heap_call_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_heap_call_counter PRIVATE ${FLIPNET_WARNINGS})

# flipnet-ecu: the ECU firmware (docs/ecu.md). The loop is runtime/control and
# ports/linux/loop_driver; this folder holds its command line, reporter and summary. Only
# header-only libraries beyond the runtime and the port, so it cross-compiles.
add_library(flipnet_ecu STATIC
  ecu_options.cc
  event_reporter.cc
  ecu_summary_json.cc
  ecu_summary_text.cc
)
target_include_directories(flipnet_ecu PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_ecu PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_ecu PUBLIC flipnet_port_linux flipnet_tool_files
  PRIVATE flipnet_number_text nlohmann_json::nlohmann_json)
find_package(Threads REQUIRED)
target_link_libraries(flipnet_ecu PUBLIC Threads::Threads)

add_executable(flipnet-ecu main.cc)
target_compile_options(flipnet-ecu PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet-ecu PRIVATE flipnet_ecu CLI11::CLI11)

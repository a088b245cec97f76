# flipnet-latency: step-time profiler and CAN latency probe (docs/latency.md). Everything but
# main.cc is the library flipnet_latency, which tests/latency links. Only header-only libraries
# beyond the runtime and the Linux port, so it cross-compiles like flipnet-ecu.
add_library(flipnet_latency STATIC
  cache_evictor.cc
  can_probe.cc
  can_target.cc
  histogram.cc
  input_rows.cc
  latency_options.cc
  latency_report.cc
  latency_svg.cc
  machine_info.cc
  progress.cc
  report_csv.cc
  report_json.cc
  report_text.cc
  resource_usage.cc
  statistics.cc
  step_measurement.cc
)
target_include_directories(flipnet_latency PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_latency PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_latency PUBLIC flipnet_port_linux flipnet_can_peer flipnet_heap_call_counter
  flipnet_observation_csv flipnet_svg_plot flipnet_tool_files
  PRIVATE flipnet_number_text nlohmann_json::nlohmann_json)

# What the report says about the build: the flags the runtime was compiled with, and whether
# they target this machine (FLIPNET_NATIVE) or the portable baseline.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(latency_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
set(latency_target portable)
if(FLIPNET_NATIVE)
  set(latency_flags "${latency_flags} ${FLIPNET_NATIVE_FLAGS}")
  set(latency_target native)
endif()
if(FLIPNET_SANITIZE)
  set(latency_flags "${latency_flags} -fsanitize=address,undefined -O1 -g1")
endif()
set_source_files_properties(machine_info.cc PROPERTIES COMPILE_DEFINITIONS
  "FLIPNET_LATENCY_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";FLIPNET_LATENCY_CXX_FLAGS=\"${latency_flags}\";FLIPNET_LATENCY_TARGET=\"${latency_target}\"")

add_executable(flipnet-latency main.cc)
target_compile_options(flipnet-latency PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet-latency PRIVATE flipnet_latency flipnet_observation_csv_flags)

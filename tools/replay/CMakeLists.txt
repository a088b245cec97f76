add_executable(flipnet-replay main.cc)
target_compile_options(flipnet-replay PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet-replay PRIVATE flipnet_port_linux flipnet_observation_csv_flags flipnet_tool_files)

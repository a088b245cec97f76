add_library(flipnet_observation_csv STATIC csv_fields.cc observation_csv.cc observation_number.cc)
target_include_directories(flipnet_observation_csv PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_observation_csv PRIVATE ${FLIPNET_WARNINGS})
# The flags of the tools that read observation CSVs (CLI11, so not in the fuzzed reader).
add_library(flipnet_observation_csv_flags STATIC observation_csv_flags.cc)
target_compile_options(flipnet_observation_csv_flags PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_observation_csv_flags PUBLIC flipnet_observation_csv CLI11::CLI11)

add_executable(flipnet-replay main.cc)
target_compile_options(flipnet-replay PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet-replay PRIVATE flipnet_port_linux flipnet_observation_csv_flags)

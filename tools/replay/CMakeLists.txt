add_library(flipnet_observation_csv STATIC csv_fields.cc observation_csv.cc observation_number.cc)
target_include_directories(flipnet_observation_csv PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_observation_csv PRIVATE ${FLIPNET_WARNINGS})
# The flags of the tools that read observation CSVs (header-only, observation_csv_flags.h).
add_library(flipnet_observation_csv_flags INTERFACE)
target_link_libraries(flipnet_observation_csv_flags INTERFACE flipnet_observation_csv CLI11::CLI11)

add_executable(flipnet-replay main.cc)
target_compile_options(flipnet-replay PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet-replay PRIVATE flipnet_port_linux flipnet_observation_csv_flags)

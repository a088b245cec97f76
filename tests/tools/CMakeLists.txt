add_executable(test_tools test_main.cc test_observation_csv_rejects_bad_rows.cc)
target_compile_options(test_tools PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(test_tools PRIVATE flipnet_observation_csv Catch2::Catch2)
catch_discover_tests(test_tools)

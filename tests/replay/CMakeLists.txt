add_executable(test_observation_csv test_observation_csv_rejects_bad_rows.cc
  test_observation_csv_reads_numpy_and_pandas.cc test_observation_csv_marks_episode_resets.cc)
target_compile_options(test_observation_csv PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_observation_csv PRIVATE ${FLIPNET_TEST_DEFINITIONS})
target_link_libraries(test_observation_csv PRIVATE flipnet_observation_csv flipnet_catch_main)
catch_discover_tests(test_observation_csv)

flipnet_target_command(replay_command flipnet-replay)
add_test(NAME replay_cli.bad_input_and_existing_output
  COMMAND ${CMAKE_COMMAND} -DREPLAY=${replay_command}
    -DBLOB=${PROJECT_SOURCE_DIR}/models/double-integrator/flipnet.flip
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/replay_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_cli.cmake)
add_test(NAME replay_cli.numpy_and_pandas_files_and_reset_markers
  COMMAND ${CMAKE_COMMAND} -DREPLAY=${replay_command}
    -DBLOB=${PROJECT_SOURCE_DIR}/models/double-integrator/flipnet.flip
    -DOBSERVATIONS=${PROJECT_SOURCE_DIR}/models/double-integrator/flipnet-observations.csv
    -DFIXTURES=${CMAKE_CURRENT_SOURCE_DIR}/fixtures
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/replay_formats
    -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_formats.cmake)

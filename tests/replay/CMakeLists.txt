add_executable(test_observation_csv test_observation_csv_rejects_bad_rows.cc
  test_observation_csv_reads_numpy_and_pandas.cc test_observation_csv_marks_episode_resets.cc
  test_observation_csv_refuses_lines_beyond_its_limits.cc test_replay_step_times.cc)
target_compile_options(test_observation_csv PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_observation_csv PRIVATE ${FLIPNET_TEST_DEFINITIONS})
target_link_libraries(test_observation_csv PRIVATE flipnet_observation_csv flipnet_replay
  flipnet_catch_main)
catch_discover_tests(test_observation_csv)

# Every tool's output files: temporaries, streamed outputs, write_file_atomically (tools/common).
add_executable(test_output_files test_output_files_touch_nothing_but_the_output.cc)
target_compile_options(test_output_files PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(test_output_files PRIVATE flipnet_tool_files flipnet_catch_main)
catch_discover_tests(test_output_files TEST_PREFIX "file_io.")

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
add_test(NAME replay_cli.touches_no_file_but_its_output
  COMMAND ${CMAKE_COMMAND} -DREPLAY=${replay_command}
    -DBLOB=${PROJECT_SOURCE_DIR}/models/double-integrator/flipnet.flip
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/replay_output_files
    -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_output_files.cmake)
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME replay_cli.stopped_by_a_signal_leaves_no_file
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay_signal_test.py
      $<TARGET_FILE:flipnet-replay> ${PROJECT_SOURCE_DIR}/models/double-integrator/flipnet.flip
      ${CMAKE_CURRENT_BINARY_DIR}/replay_signal)
  set_tests_properties(replay_cli.stopped_by_a_signal_leaves_no_file PROPERTIES TIMEOUT 60)
endif()

# Hostile observation files through the real flipnet-replay, in time and memory
# (tests/support/bounded_test.cmake): a 1 GiB line is refused at the line limit, 4 MiB.
flipnet_add_bounded_test(NAME replay_bounded.line_of_1_gib_refused_at_the_line_limit
  GENERATOR ${CMAKE_CURRENT_SOURCE_DIR}/make_hostile_observations.py CASE line_of_1_gib
  INPUT observations.csv
  EXPECT_ERROR "^flipnet-replay: error: [^\n]*observations.csv:1: line length: more than 4194304 bytes. the limit is 4194304\n$"
  COMMAND $<TARGET_FILE:flipnet-replay> ${PROJECT_SOURCE_DIR}/models/double-integrator/flipnet.flip
    --input @INPUT@ --output @WORK@/actions.csv)

# Tests of the DBC reader (tools/dbc): unit tests (test_dbc, Catch2) against the production DBC
# files in tests/fixtures/third_party/dbc, canmatrix's summaries of them in fixtures/ (written by
# make_reference.py, committed) and DBC texts written in the tests; and flipnet-dbc's CLI.
if(NOT TARGET flipnet_dbc)
  return()
endif()

add_executable(test_dbc
  dbc_test_support.cc
  test_attributes_and_defaults.cc
  test_damaged_files_never_crash.cc
  test_find_signal.cc
  test_ids_and_frames.cc
  test_malformed_lines_name_their_line.cc
  test_multiplexing.cc
  test_reader_matches_reference.cc
  test_signal_layout_and_types.cc
  test_text_encoding_and_line_endings.cc
  test_tolerated_quirks.cc
)
target_include_directories(test_dbc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(test_dbc PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_dbc PRIVATE ${FLIPNET_TEST_DEFINITIONS})
target_link_libraries(test_dbc PRIVATE flipnet_dbc nlohmann_json::nlohmann_json flipnet_catch_main)
catch_discover_tests(test_dbc TEST_PREFIX "dbc.")

add_test(NAME dbc_cli.listing_errors_and_strict
  COMMAND ${CMAKE_COMMAND} -DDBC_TOOL=$<TARGET_FILE:flipnet-dbc>
    -DFIXTURES=${FLIPNET_THIRD_PARTY_FIXTURES}/dbc
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/dbc_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/dbc_cli.cmake)

# --- Hostile and oversized DBC files (make_hostile_dbc.py) under 20 s and 1 GiB: each limit of the
# reader refuses at once, naming itself and the value; files at a limit are read in linear time.
set(hostile ${CMAKE_CURRENT_SOURCE_DIR}/make_hostile_dbc.py)
# dbc_bounded(NAME CASE <EXPECT_ERROR regex | EXPECT_SUCCESS> [SECONDS s]): flipnet-dbc on it. A
# ';' would split the regex into two arguments: '.' stands for the one in "N; the limit is M".
function(dbc_bounded name case)
  flipnet_add_bounded_test(NAME dbc_bounded.${name} GENERATOR ${hostile} CASE ${case}
    INPUT ${case}.dbc ${ARGN} COMMAND $<TARGET_FILE:flipnet-dbc> -q @INPUT@)
endfunction()
dbc_bounded(100000_messages_are_refused_at_the_message_limit messages_over_the_limit
  EXPECT_ERROR "messages_over_the_limit.dbc:196617: messages: 65537. the limit is 65536")
# The old duplicate scans took 11.6 s on this file (29.6 s at load average 7), the reader now 1.1 s
# (3.6 s at load 7): 10 s catches a quadratic scan on any load.
dbc_bounded(65536_messages_are_read_in_linear_time messages_at_the_limit EXPECT_SUCCESS SECONDS 10)
dbc_bounded(100000_signals_in_one_message_are_refused signals_in_one_message_over_the_limit
  EXPECT_ERROR ":4106: signals in message 'Big': 4097. the limit is 4096")
dbc_bounded(4096_signals_in_one_message_are_read signals_in_one_message_at_the_limit
  EXPECT_SUCCESS)
dbc_bounded(262145_signals_are_refused_at_the_signal_limit signals_over_the_limit
  EXPECT_ERROR ":262218: signals: 262145. the limit is 262144")
dbc_bounded(100000_nodes_are_refused_at_the_node_limit nodes_over_the_limit
  EXPECT_ERROR ":47: nodes: 4097. the limit is 4096")
dbc_bounded(4096_nodes_are_read nodes_at_the_limit EXPECT_SUCCESS)
dbc_bounded(100000_repeated_nodes_are_refused_at_the_warning_limit
  repeated_nodes_over_the_warning_limit EXPECT_ERROR ":107: warnings: 10001. the limit is 10000")
dbc_bounded(a_value_table_of_100000_entries_is_refused value_table_over_the_limit
  EXPECT_ERROR ":664: value descriptions in VAL_TABLE_ Big: 65537. the limit is 65536")
dbc_bounded(receivers_beyond_the_entry_limit_are_refused receivers_over_the_entry_limit
  EXPECT_ERROR "mux ranges and attributes: 1048577. the limit is 1048576")
# 48 MiB of '(': the old reader lexed all of it first (3.1 GB, 21 s).
dbc_bounded(megabytes_of_parentheses_stop_at_the_first megabytes_of_parentheses
  EXPECT_ERROR "megabytes_of_parentheses.dbc:1: expected a DBC keyword to start a statement")
dbc_bounded(megabytes_of_parentheses_in_a_skipped_statement_are_read_in_one_pass
  megabytes_of_parentheses_in_a_skipped_statement EXPECT_SUCCESS)
dbc_bounded(a_line_beyond_1_MiB_is_refused line_over_the_limit
  EXPECT_ERROR "line_over_the_limit.dbc:9: line length: 1048583 bytes. the limit is 1048576 bytes")
# read_file_bytes's refusal: the file's size is checked before any byte is read.
dbc_bounded(a_file_beyond_64_MiB_is_refused file_over_the_limit
  EXPECT_ERROR "file_over_the_limit.dbc: DBC file of 67108865 bytes is too large. the limit is 67108864")

# The exporter refuses to bind a signal whose physical values float32 cannot carry, naming the
# signal, its scaling and float32's range (docs/can-codec.md); the old exporter bound it.
if(TARGET flipnet-export)
  set(pendulum ${FLIPNET_THIRD_PARTY_FIXTURES}/gops/ddpg_gym_pendulum)
  foreach(case scaling range)
    if(case STREQUAL scaling)
      set(expect "--obs item 3: .*signal_scaling_beyond_float32.dbc:12: signal 'Sensors.Speed' \\(factor 1e\\+308, offset 0\\) decodes its raw values 0..255 to 0..inf, beyond float32's range -3.4028235e\\+38 to 3.4028235e\\+38")
    else()
      set(expect "--obs item 3: .*signal_range_beyond_float32.dbc:12: signal 'Sensors.Speed' has the range \\[0\\|1e\\+39\\], beyond float32's range")
    endif()
    flipnet_add_bounded_test(NAME dbc_bounded.export_refuses_a_signal_${case}_beyond_float32
      GENERATOR ${hostile} CASE signal_${case}_beyond_float32
      INPUT signal_${case}_beyond_float32.dbc EXPECT_ERROR "${expect}"
      COMMAND $<TARGET_FILE:flipnet-export> ${pendulum} -o @WORK@/bound.flip --dbc @INPUT@
        --obs Angle,Rate,Speed --act Torque --rx-timeout-ms 100)
  endforeach()
endif()

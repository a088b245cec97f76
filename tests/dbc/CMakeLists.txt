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

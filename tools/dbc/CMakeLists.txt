# DBC reader of the host tools (docs/dbc.md): the library the exporter binds signals with, and
# flipnet-dbc to look at a file the way the exporter sees it. Host-only: exceptions (ToolError).
add_library(flipnet_dbc STATIC
  dbc_annotation_parser.cc
  dbc_attributes.cc
  dbc_cursor.cc
  dbc_error.cc
  dbc_lexer.cc
  dbc_listing.cc
  dbc_lookup.cc
  dbc_message_parser.cc
  dbc_numbers.cc
  dbc_parse_state.cc
  dbc_reader.cc
  dbc_signal_layout.cc
)
target_include_directories(flipnet_dbc PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_dbc PRIVATE ${FLIPNET_WARNINGS})
# read_file_bytes, is_valid_utf8 and printable are the tools' own (tools/common): no libzip or
# OpenSSL here.
target_link_libraries(flipnet_dbc PRIVATE flipnet_tool_files flipnet_printable_text)

if(FLIPNET_BUILD_HOST_TOOLS)
  add_executable(flipnet-dbc main.cc)
  target_compile_options(flipnet-dbc PRIVATE ${FLIPNET_WARNINGS})
  target_link_libraries(flipnet-dbc PRIVATE flipnet_dbc CLI11::CLI11)
endif()

# Tests of the exporter's checkpoint readers. Fixtures: fixtures/ (made by make_fixtures.py,
# committed) and the real GOPS runs in tests/fixtures/third_party/gops.
add_executable(test_checkpoint
  test_checkpoint_reader.cc
  test_gops_run.cc
  test_hostile_inputs_never_crash.cc
  test_pickle_machine_limits.cc
  test_pickle_refuses_globals.cc
  test_safetensors_validation.cc
  test_support.cc
  test_torch_zip_refusals.cc
  test_torch_zip_values.cc
  test_torch_zip_views.cc
  test_whole_modules_and_wrapped_state_dicts.cc
)
target_include_directories(test_checkpoint PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(test_checkpoint PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_checkpoint PRIVATE
  FLIPNET_CHECKPOINT_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  FLIPNET_THIRD_PARTY_FIXTURES="${FLIPNET_THIRD_PARTY_FIXTURES}")
target_link_libraries(test_checkpoint PRIVATE flipnet_checkpoint flipnet_tool_files libzip::zip
  flipnet_catch_main)
catch_discover_tests(test_checkpoint WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

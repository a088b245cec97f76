# flipnet-sim: unit tests (test_sim, Catch2, named sim.*) and command-line tests (sim_cli.*).
if(NOT TARGET flipnet_sim)
  return()
endif()

add_executable(test_sim
  test_closed_loop_is_deterministic_per_seed.cc
  test_lqr_matches_numpy_reference.cc
  test_metrics_on_hand_computed_trace.cc
  test_noise_spec_parsing.cc
  test_plant_clamps_and_names_bad_actions.cc
  test_plants_match_torch_twins.cc
  test_random_stream_is_pinned.cc
  test_svg_is_well_formed.cc
)
target_compile_options(test_sim PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_sim PRIVATE ${FLIPNET_TEST_DEFINITIONS})
target_link_libraries(test_sim PRIVATE flipnet_sim flipnet_number_text flipnet_minimal_xml
  nlohmann_json::nlohmann_json flipnet_catch_main)
catch_discover_tests(test_sim TEST_PREFIX "sim.")

set(sim_tool $<TARGET_FILE:flipnet-sim>)
set(shipped_blob ${PROJECT_SOURCE_DIR}/models/double-integrator/flipnet.flip)
set(cli ${CMAKE_CURRENT_BINARY_DIR}/cli)

add_test(NAME sim_cli.sweep_table_json_levels_and_svg
  COMMAND ${CMAKE_COMMAND} -DSIM=${sim_tool} -DWORK_DIR=${cli}/sweep
    -P ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_sweep_and_svg.cmake)

# The blobs with other dimensions (and a baseline MLP) come from the test models, exported.
if(NOT TARGET flipnet_test_models OR NOT TARGET flipnet_export)
  message(WARNING "flipnet_test_models or flipnet_export is missing: the sim_cli blob tests are not built")
  return()
endif()
add_executable(make_sim_test_blobs make_sim_test_blobs.cc)
target_link_libraries(make_sim_test_blobs PRIVATE flipnet_test_models flipnet_export)
add_test(NAME sim_cli.make_test_blobs COMMAND make_sim_test_blobs ${cli}/blobs)
set_tests_properties(sim_cli.make_test_blobs PROPERTIES FIXTURES_SETUP sim_blobs)

add_test(NAME sim_cli.same_seed_gives_identical_json_and_csv
  COMMAND ${CMAKE_COMMAND} -DSIM=${sim_tool} -DBLOB=${shipped_blob}
    -DBASELINE=${cli}/blobs/mlp_2x1.flip -DWORK_DIR=${cli}/same_seed
    -P ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_same_seed_same_bytes.cmake)
add_test(NAME sim_cli.bad_arguments_and_existing_outputs_are_refused
  COMMAND ${CMAKE_COMMAND} -DSIM=${sim_tool} -DBLOB=${shipped_blob} -DBLOB_DIR=${cli}/blobs
    -DWORK_DIR=${cli}/bad_arguments -P ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_bad_arguments.cmake)
set_tests_properties(sim_cli.same_seed_gives_identical_json_and_csv
  sim_cli.bad_arguments_and_existing_outputs_are_refused PROPERTIES FIXTURES_REQUIRED sim_blobs)

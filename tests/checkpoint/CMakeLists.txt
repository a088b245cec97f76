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

# Hostile checkpoints through the real flipnet-export, each at the size that once cost minutes or
# gigabytes (make_hostile_checkpoints.py makes them at test time): each is refused, naming the
# limit it meets, within 20 s and 1 GiB, or (a legitimate size) read in linear time.
if(TARGET flipnet-export)
  set(hostile ${CMAKE_CURRENT_SOURCE_DIR}/make_hostile_checkpoints.py)
  set(export $<TARGET_FILE:flipnet-export>)
  function(checkpoint_bounded name case expect)
    flipnet_add_bounded_test(NAME checkpoint_bounded.${name} GENERATOR ${hostile} CASE ${case}
      INPUT in EXPECT_ERROR "${expect}" COMMAND ${export} @INPUT@ -o @WORK@/out.flip ${ARGN})
  endfunction()

  # Key detection: one pass over the keys, and bounds on what it compares.
  checkpoint_bounded(numbered_keys_60k_are_scanned_in_linear_time numbered_tensors_60k
    "no known policy layout in the checkpoint")
  checkpoint_bounded(tensor_count_above_65536_is_refused numbered_tensors_over_limit
    "state dict of 70000 tensors is too many.*the limit is 65536")
  checkpoint_bounded(linear_chain_prefixes_above_64_are_refused chain_prefixes_65
    "more than 64 key prefixes holding nn.Linear layers.*the limit is 64")
  checkpoint_bounded(nested_chain_candidates_above_4_keys_per_tensor_are_refused nested_chains_64
    "the candidate policy layouts use [0-9]+ keys in all, more than 4 per tensor.*the limit is 240320")
  checkpoint_bounded(tensor_name_above_1024_bytes_is_refused long_tensor_name
    "tensor name 'w+\\.\\.\\.' of 2000 bytes is too long.*the limit is 1024")

  # Work a torch.save pickle declares but does not pay for.
  checkpoint_bounded(stride_zero_views_above_32mi_elements_together_are_refused
    stride_zero_views_3g "the tensors hold more than 33554432 elements together.*the limit is 33554432")
  checkpoint_bounded(one_long_key_shared_by_10k_dicts_is_stored_once shared_long_key_10k_dicts
    "holds no state dict \\(a dict of tensors\\) and no module.*the file holds 'junk' \\(list\\)")
  checkpoint_bounded(set_copies_above_the_value_limit_are_refused set_copies_2000
    "set\\(\\) copies more than 2097152 items in all.*the limit is 2097152")
  checkpoint_bounded(shared_submodules_above_65536_visits_are_refused shared_module_pairs_30
    "more than 65536 modules reached at module '[ab.]+'.*the limit is 65536")

  # safetensors: a streaming header parse, and bounds on what it lists and widens.
  checkpoint_bounded(safetensors_header_of_60k_entries_parses_in_linear_time
    safetensors_60k_entries "no known policy layout in the checkpoint")
  checkpoint_bounded(safetensors_header_above_65536_entries_is_refused safetensors_70k_entries
    "header lists more than 65536 tensors.*the limit is 65536")
  checkpoint_bounded(safetensors_widened_above_32mi_elements_is_refused safetensors_wide_u8
    "the tensors hold more than 33554432 elements together.*the limit is 33554432")
  checkpoint_bounded(safetensors_header_nested_20m_deep_is_refused safetensors_deep_20m
    "header nests deeper than 16 objects and arrays.*the limit is 16")
  checkpoint_bounded(safetensors_metadata_above_4096_keys_is_refused safetensors_metadata_5m_keys
    "header object '__metadata__' has more than 4096 keys.*the limit is 4096")
  checkpoint_bounded(safetensors_shape_above_64_dimensions_is_refused safetensors_long_shape
    "tensor 't': 'shape' has more than 64 dimensions.*the limit is 64")

  # GOPS run folders: config.json's size, depth and dimensions, and what the apprfunc link is.
  checkpoint_bounded(gops_obsv_dim_above_65536_is_refused gops_huge_obsv_dim
    "config.json: key 'obsv_dim' is 200000000, .*the limit is 65536")
  checkpoint_bounded(gops_config_above_4mib_is_refused_unread gops_deep_config_20m
    "config.json: JSON config of 40000019 bytes is too large.*the limit is 4194304")
  checkpoint_bounded(gops_config_nested_above_32_is_refused gops_deep_config_2m
    "config.json: JSON nests deeper than 32 arrays and objects \\(at byte 49\\).*the limit is 32")
  checkpoint_bounded(gops_apprfunc_linked_to_proc_pagemap_is_refused gops_pagemap_apprfunc
    "apprfunc_1.pkl: checkpoint yields more bytes than its declared size of 0")

  # Whole-file reads: the declared size against the kind's cap, before a byte is read.
  checkpoint_bounded(checkpoint_above_256mib_is_refused_unread checkpoint_3g_sparse
    "checkpoint of 3221225472 bytes is too large.*the limit is 268435456")
  flipnet_add_bounded_test(NAME checkpoint_bounded.blob_above_256mib_is_refused_as_a_blob
    GENERATOR ${hostile} CASE blob_300m_sparse INPUT big.flip
    EXPECT_ERROR "big.flip: blob of 314572800 bytes is too large.*the limit is 268435456"
    COMMAND ${export} --inspect @INPUT@)
endif()

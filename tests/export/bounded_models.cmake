# Hostile models under the 20 s / 1 GiB budget (support/bounded_test.cmake), each input made at
# test time by make_hostile_models.py at the size that used to fail: a FlipNet window of 4096
# rows, self-tests of 10^5 rows or 3.4e10 multiply-adds, an I/O section of 2^32-1 messages and
# sparse 3 GiB files. Each refusal names its limit and the value ('.' stands for the ';' of the
# messages, which CMake would split a list at).
if(CMAKE_CROSSCOMPILING OR NOT TARGET flipnet-export OR NOT TARGET flipnet-replay)
  return()
endif()
set(hostile ${CMAKE_CURRENT_SOURCE_DIR}/make_hostile_models.py)
set(replay $<TARGET_FILE:flipnet-replay>)

# A checkpoint: exported (in linear time), or refused by the exporter's limit.
flipnet_add_bounded_test(NAME export_bounded.obs_len_4096_exports_in_time
  GENERATOR ${hostile} CASE flipnet_obs_len_4096 INPUT policy.safetensors EXPECT_SUCCESS
  OUTPUTS model.flip
  COMMAND ${exporter} @INPUT@ -o @WORK@/model.flip --activation gelu --window-order oldest-first
    --window-pad first)
flipnet_add_bounded_test(NAME export_bounded.obs_len_4097_refused_by_the_obs_len_limit
  GENERATOR ${hostile} CASE flipnet_obs_len_4097 INPUT policy.safetensors
  EXPECT_ERROR "obs_len 4097. the limit is 4096"
  COMMAND ${exporter} @INPUT@ -o @WORK@/model.flip --activation gelu)

# A blob, through the ECU loader as flipnet-replay runs it, and through --inspect.
function(bounded_blob name case expect_replay expect_inspect)
  flipnet_add_bounded_test(NAME export_bounded.${name}_refused_by_replay
    GENERATOR ${hostile} CASE ${case} INPUT model.flip EXPECT_ERROR "${expect_replay}"
    COMMAND ${replay} @INPUT@ -i @INPUT@ -o @WORK@/actions.csv)
  if(expect_inspect)
    flipnet_add_bounded_test(NAME export_bounded.${name}_refused_by_inspect
      GENERATOR ${hostile} CASE ${case} INPUT model.flip EXPECT_ERROR "${expect_inspect}"
      COMMAND ${exporter} --inspect @INPUT@)
  endif()
endfunction()
bounded_blob(self_test_rows_1e5 self_test_rows_1e5
  "self-test rows 100000. the limit is 8192" "self-test rows 100000. the limit is 8192")
bounded_blob(self_test_work_8192_rows self_test_work_8192_rows
  "self-test multiply-adds \\(rows x step\\) 34393325568. the limit is 4294967296"
  "self-test multiply-adds \\(rows x step\\) 34393325568. the limit is 4294967296")
bounded_blob(io_message_count_2e32 io_message_count_2e32
  "I/O section \\(CAN binding\\): .*I/O message count #4294967295"
  "prepare_io_binding: .*I/O message count #4294967295")
bounded_blob(sparse_3gib_zeros sparse_3gib_zeros "bad magic in the header" "")
bounded_blob(sparse_3gib_after_blob sparse_3gib_after_blob
  "the header declares a 19648-byte blob, but the file has 3221225472 bytes" "")
bounded_blob(sparse_3gib_header_claims_its_size sparse_3gib_header_claims_it
  "blob file size 3221225472 bytes. the limit is 268435456" "")

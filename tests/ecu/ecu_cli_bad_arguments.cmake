# Bad command lines stop flipnet-ecu with exit status 1 and "flipnet-ecu: error: ..." naming the
# flag or file, before it opens a socket or runs a cycle; an existing --stats-json is never
# replaced without --force. Variables: ECU, BLOBS (tests/control's blobs), WORK_DIR.
# ECU may start with an emulator's words, "|"-joined (cmake/target_runner.cmake).
string(REPLACE "|" ";" ECU "${ECU}")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/../support/cli_test.cmake")

function(expect_failure name pattern)
  expect_cli_failure(NAME ${name} MATCHES "^flipnet-ecu: error: .*${pattern}" EXIT_CODE 1
    TIMEOUT 20 COMMAND ${ECU} ${ARGN})
endfunction()

set(ok --model "${BLOBS}/flipnet.flip" --can vcan0)
expect_failure(no_model "--model is required" --can vcan0)
expect_failure(no_can "--can is required" --model "${BLOBS}/flipnet.flip")
expect_failure(period_low "--period-us 50: must be 100 to 10000000 us" ${ok} --period-us 50)
expect_failure(period_text "--period-us" ${ok} --period-us fast)
expect_failure(deadline_over_period "--deadline-us 20000: must be 1 to 10000 us \\(at most the period\\)"
  ${ok} --deadline-us 20000)
expect_failure(stale_zero_is_default_negative_not "--stale-ms -5: must be 1 to 600000 ms"
  ${ok} --stale-ms -5)
expect_failure(priority "--rt-priority 120: must be 1 to 99" ${ok} --rt-priority 120)
expect_failure(cpu "--cpu -3: must be 0 to 1023" ${ok} --cpu -3)
expect_failure(duration "--duration-s: must be 0" ${ok} --duration-s -1)
expect_failure(safe_text "--safe-action: 'brake' is not a finite number" ${ok} --safe-action brake)
expect_failure(safe_nan "--safe-action: 'nan' is not a finite number" ${ok} --safe-action nan)
expect_failure(safe_count "--safe-action: 2 values, the model has 1 actions" ${ok} --safe-action 0,0)
expect_failure(safe_range "safe action value outside its signal" ${ok} --safe-action 1.5)
expect_failure(status_id_text "--status-id 'status': not a CAN id" ${ok} --status-id status)
expect_failure(status_id_wide "--status-id '0x20000000': above the 29-bit maximum" ${ok}
  --status-id 0x20000000)
expect_failure(status_id_bound "status frame id \\(bound message\\)" ${ok} --status-id 0x100)
expect_failure(trigger_sent "--trigger 'LK_SteerCmd': not a received message of the blob's binding; received: LK_Lateral \\(0x100\\), LK_Heading \\(0x101\\)"
  ${ok} --trigger LK_SteerCmd)
expect_failure(trigger_unknown "--trigger 'Nope': not a received message" ${ok} --trigger Nope)
expect_failure(missing_model "no_such.flip: No such file or directory" --model "${WORK_DIR}/no_such.flip"
  --can vcan0)
file(WRITE "${WORK_DIR}/garbage.flip" "this is not a blob, not even close to one...................")
expect_failure(garbage_model "garbage.flip: .*bad magic" --model "${WORK_DIR}/garbage.flip" --can vcan0)
expect_failure(unbound_model "unbound.flip: the blob has no CAN binding; export it with --dbc"
  --model "${BLOBS}/unbound.flip" --can vcan0)
file(WRITE "${WORK_DIR}/existing.json" "keep me")
expect_failure(existing_stats "--stats-json .*existing.json: exists; pass --force" ${ok}
  --stats-json "${WORK_DIR}/existing.json")
file(READ "${WORK_DIR}/existing.json" kept)
if(NOT kept STREQUAL "keep me")
  message(FATAL_ERROR "existing_stats: the file was changed")
endif()
expect_failure(no_such_interface "--can: " --model "${BLOBS}/flipnet.flip" --can nosuchcan0)
expect_failure(unknown_flag "--frobnicate" ${ok} --frobnicate)

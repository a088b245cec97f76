# Bad command lines stop flipnet-latency with exit status 1 and "flipnet-latency: error: ..."
# naming the flag or file, before anything is measured or written; an existing output is never
# replaced without --force. Variables: LATENCY, SOURCE_DIR, WORK_DIR.
# LATENCY may start with an emulator's words, "|"-joined (cmake/target_runner.cmake).
string(REPLACE "|" ";" LATENCY "${LATENCY}")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/../support/cli_test.cmake")

function(expect_failure name pattern)
  expect_cli_failure(NAME ${name} MATCHES "^flipnet-latency: error: .*${pattern}" EXIT_CODE 1
    TIMEOUT 30 NO_STDOUT COMMAND ${LATENCY} ${ARGN})
endfunction()

set(small "${SOURCE_DIR}/models/benchmark/small.flip")
set(lk "${SOURCE_DIR}/models/lane-keeping/flipnet.flip")
set(json --json "${WORK_DIR}/out.json")
expect_failure(no_model "MODEL.flip is required")
expect_failure(steps_zero "--steps 0: must be 1 to 20000000" ${small} --steps 0)
expect_failure(steps_huge "--steps 30000000: must be 1 to 20000000" ${small} --steps 30000000)
expect_failure(steps_text "--steps" ${small} --steps ten)
expect_failure(warmup_negative "--warmup -5: must be 0 to 10000000" ${small} --warmup -5)
expect_failure(period_short "--period-us 5: must be 10 to 10000000 us" ${small} --period-us 5)
expect_failure(budget_negative "--budget-us: must be above 0 and at most 1e7 us" ${small}
  --budget-us -1)
expect_failure(budget_nan "--budget-us: must be above 0" ${small} --budget-us nan)
expect_failure(budget_tiny "--budget-us: below the 1 ns resolution" ${small} --budget-us 0.0001)
expect_failure(bin_negative "--bin-ns -1: must be 1 to 1000000000 ns" ${small} --bin-ns -1)
expect_failure(priority "--rt-priority 120: must be 1 to 99" ${small} --rt-priority 120)
expect_failure(cpu "--cpu -3: must be 0 to 1023" ${small} --cpu -3)
expect_failure(evict_without_cold "--evict-bytes needs --cold-cache" ${small} --evict-bytes 9000000)
expect_failure(evict_small "--evict-bytes 100: must be 4096 to" ${small} --cold-cache --evict-bytes 100)
expect_failure(peer_timeout_without_can "--peer-timeout-ms needs --can IFACE" ${small}
  --peer-timeout-ms 50)
expect_failure(connect_without_can "--connect-timeout-ms needs --can IFACE" ${small}
  --connect-timeout-ms 50)
expect_failure(trigger_without_can "--trigger needs --can IFACE" ${small} --trigger LK_Sensors)
expect_failure(same_outputs "--json and --csv name the same file" ${small} ${json}
  --csv "${WORK_DIR}/out.json")
expect_failure(missing_model "no_such.flip: No such file or directory" "${WORK_DIR}/no_such.flip")
file(WRITE "${WORK_DIR}/garbage.flip" "this is not a blob, not even close to one...................")
expect_failure(garbage_model "garbage.flip: .*bad magic" "${WORK_DIR}/garbage.flip")
expect_failure(missing_input "--input .*none.csv: cannot open for reading" ${small} --input
  "${WORK_DIR}/none.csv")
file(WRITE "${WORK_DIR}/bad.csv" "# ten values per row\n1,2,3,4,5,6,7,8,9,10\n1,2,x,4,5,6,7,8,9,10\n")
expect_failure(bad_row "bad.csv:3: field 3: not a number: 'x'" ${small} --input "${WORK_DIR}/bad.csv")
file(WRITE "${WORK_DIR}/narrow.csv" "1,2,3\n")
expect_failure(narrow_row "narrow.csv:1: expected 10 values \\(the model's obs_dim\\), found 3"
  ${small} --input "${WORK_DIR}/narrow.csv")
file(WRITE "${WORK_DIR}/empty.csv" "# nothing\n")
expect_failure(empty_input "--input .*empty.csv: no observation rows" ${small} --input
  "${WORK_DIR}/empty.csv")
expect_failure(can_unbound "small.flip: the blob has no CAN binding" ${small} --can vcan0)
expect_failure(can_trigger "--trigger 'Nope': not a received message of the blob's binding; received: LK_Sensors"
  ${lk} --can vcan0 --trigger Nope)
expect_failure(can_trigger_sent "--trigger 'LK_SteerCmd': not a received message" ${lk} --can vcan0
  --trigger LK_SteerCmd)
expect_failure(can_period "--period-us 50: with --can must be 100 to 10000000 us" ${lk} --can vcan0
  --period-us 50)
expect_failure(can_interface "--can: .*nosuchcan0" ${lk} --can nosuchcan0 --steps 5)
file(WRITE "${WORK_DIR}/episodes.csv" "0.1,0.2\n0.1,0.3\n# reset\n0.2,0.1\n")
expect_failure(can_reset_marker
  "--input .*episodes.csv:4: '# reset' markers cannot be sent to the ECU with --can" ${lk}
  --can nosuchcan0 --input "${WORK_DIR}/episodes.csv")
expect_failure(header_and_no_header "--header excludes --no-header" ${small} --header --no-header)
expect_failure(unknown_flag "--frobnicate" ${small} --frobnicate)
foreach(kind json csv svg)
  file(WRITE "${WORK_DIR}/existing.${kind}" "keep me")
  expect_failure(existing_${kind} "--${kind} .*existing.${kind}: exists; pass --force to replace it"
    ${small} --steps 10 --${kind} "${WORK_DIR}/existing.${kind}")
  file(READ "${WORK_DIR}/existing.${kind}" kept)
  if(NOT kept STREQUAL "keep me")
    message(FATAL_ERROR "existing_${kind}: the file was changed")
  endif()
endforeach()
if(EXISTS "${WORK_DIR}/out.json")
  message(FATAL_ERROR "a refused command line wrote ${WORK_DIR}/out.json")
endif()

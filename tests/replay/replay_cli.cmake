# Command-line behaviour of flipnet-replay that a user meets: bad rows stop it with the line
# number and a non-zero exit and leave no partial output; so does an input without rows; a
# missing --input is a usage error like the other tools'; an existing output is never overwritten
# without --force. Variables: REPLAY, BLOB, WORK_DIR.
# REPLAY may start with an emulator's words, "|"-joined (cmake/target_runner.cmake).
string(REPLACE "|" ";" REPLAY "${REPLAY}")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/../support/cli_test.cmake")

function(expect_failure name input pattern)
  file(WRITE "${WORK_DIR}/${name}.csv" "${input}")
  expect_cli_failure(NAME ${name} MATCHES "${pattern}"
    COMMAND ${REPLAY} "${BLOB}" --input "${WORK_DIR}/${name}.csv"
      --output "${WORK_DIR}/${name}.out.csv"
    NOT_WRITTEN "${WORK_DIR}/${name}.out.csv" "${WORK_DIR}/${name}.out.csv.partial")
endfunction()

expect_failure(wrong_count "0.1,0.2\n0.1,0.2,0.3\n" "${WORK_DIR}/wrong_count.csv:2: expected 2 values")
expect_failure(not_a_number "0.1,0.2\n0.3,x\n" "not_a_number.csv:2: field 2: not a number")
expect_failure(nan "nan,0.2\n" "nan.csv:1: field 1: value is NaN")
expect_failure(infinity "0.1,-inf\n" "infinity.csv:1: field 2: value is NaN or infinite")
expect_failure(header_count "p,v,a\n0.1,0.2,0.3\n"
  "header_count.csv:1: the header row names 3 columns \\(p, v, a\\); the model's obs_dim is 2")

# No data rows: an error naming the file, whatever else the file holds.
foreach(name_and_text "empty|" "comments|# p,v\n\n# recorded\n" "header_only|,p,v\n"
                      "markers_only|# reset\n# reset\n")
  string(FIND "${name_and_text}" "|" bar)
  string(SUBSTRING "${name_and_text}" 0 ${bar} name)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${name_and_text}" ${bar} -1 text)
  expect_failure(${name} "${text}"
    "^flipnet-replay: error: ${WORK_DIR}/${name}.csv: no observation rows")
endforeach()

# No --input: the tool's prefix, a pointer to --help and the usage exit status 1, as every tool
# (tools/common/tool_main.h).
execute_process(COMMAND ${REPLAY} "${BLOB}" RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 1 OR NOT err MATCHES "^flipnet-replay: error: --input[^\n]* is required \\(see --help\\)\n$")
  message(FATAL_ERROR "missing --input: rc ${rc}, stderr '${err}', stdout '${out}'")
endif()

# A blob that is not one: the runtime's own message, non-zero exit.
file(WRITE "${WORK_DIR}/garbage.flip" "this is not a blob, not even close to one...................")
execute_process(COMMAND ${REPLAY} "${WORK_DIR}/garbage.flip" --input "${WORK_DIR}/nan.csv"
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(rc EQUAL 0 OR NOT err MATCHES "bad magic")
  message(FATAL_ERROR "garbage blob: rc ${rc}, '${err}'")
endif()

# Good input works; then the same output path is refused without --force, kept intact.
file(WRITE "${WORK_DIR}/good.csv" "0.1,0.2\n0.3,0.4\n")
execute_process(COMMAND ${REPLAY} "${BLOB}" --input "${WORK_DIR}/good.csv" --output "${WORK_DIR}/good.out.csv"
  RESULT_VARIABLE rc)
file(READ "${WORK_DIR}/good.out.csv" first)
execute_process(COMMAND ${REPLAY} "${BLOB}" --input "${WORK_DIR}/good.csv" --output "${WORK_DIR}/good.out.csv"
  RESULT_VARIABLE rc ERROR_VARIABLE err)
file(READ "${WORK_DIR}/good.out.csv" second)
if(rc EQUAL 0 OR NOT err MATCHES "exists; pass --force" OR NOT first STREQUAL second)
  message(FATAL_ERROR "existing output: rc ${rc}, '${err}'")
endif()
string(REGEX MATCHALL "\n" lines "${first}")
list(LENGTH lines line_count)
if(NOT line_count EQUAL 2)
  message(FATAL_ERROR "expected 2 action rows, got '${first}'")
endif()

# A device is written in place, never replaced by a renamed file (which would turn /dev/null
# into a regular file).
execute_process(COMMAND ${REPLAY} "${BLOB}" --input "${WORK_DIR}/good.csv" --output /dev/null
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR EXISTS /dev/null.partial)
  message(FATAL_ERROR "output to /dev/null: rc ${rc}, '${err}'")
endif()
execute_process(COMMAND sh -c "test -c /dev/null" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "/dev/null is no longer a character device")
endif()

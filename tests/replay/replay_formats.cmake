# flipnet-replay on the committed numpy and pandas files of tests/replay/fixtures/: each gives,
# byte for byte, the actions of a replay of the plain rows it was made from (the first 40 rows of
# the model's recorded observations); an episode file gives a '# reset' output line at each
# marker and, after it, the actions of a fresh replay of the rows that follow.
# Variables: REPLAY, BLOB, OBSERVATIONS (the model's CSV), FIXTURES, WORK_DIR.
# REPLAY may start with an emulator's words, "|"-joined (cmake/target_runner.cmake).
string(REPLACE "|" ";" REPLAY "${REPLAY}")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# replay(OUT_VAR input [flags...]): the action CSV of a successful run, as text.
function(replay out input)
  execute_process(COMMAND ${REPLAY} "${BLOB}" --input "${input}" --output "${WORK_DIR}/out.csv"
    --force --quiet ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${input} ${ARGN}: exit status ${rc}: ${err}")
  endif()
  file(READ "${WORK_DIR}/out.csv" text)
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# rows_file(path first count): `count` data rows of OBSERVATIONS from row `first` (0-based).
function(rows_file path first count)
  file(STRINGS "${OBSERVATIONS}" lines REGEX "^[^#]")
  list(SUBLIST lines ${first} ${count} rows)
  list(JOIN rows "\n" text)
  file(WRITE "${path}" "${text}\n")
endfunction()

rows_file("${WORK_DIR}/rows_0_40.csv" 0 40)
rows_file("${WORK_DIR}/rows_0_20.csv" 0 20)
rows_file("${WORK_DIR}/rows_20_40.csv" 20 20)
replay(reference "${WORK_DIR}/rows_0_40.csv")
string(REGEX MATCHALL "\n" newlines "${reference}")
list(LENGTH newlines count)
if(NOT count EQUAL 40)
  message(FATAL_ERROR "the reference replay wrote ${count} lines, not 40")
endif()

function(expect_reference name)
  replay(got "${FIXTURES}/${name}" ${ARGN})
  if(NOT got STREQUAL reference)
    message(FATAL_ERROR "${name} ${ARGN}: actions differ from the plain rows' replay:\n${got}")
  endif()
endfunction()

expect_reference(numpy_default.txt)
expect_reference(numpy_comma.csv)
expect_reference(numpy_comma_header.csv)
expect_reference(numpy_tab_crlf.tsv)
expect_reference(pandas_index.csv)
expect_reference(pandas_no_index.csv)
expect_reference(pandas_default_names.csv)
expect_reference(pandas_space_index.txt)
expect_reference(pandas_named_index.csv --index-column)
expect_reference(pandas_default_names_no_index.csv --header)

# What was detected is stated on stderr.
execute_process(COMMAND ${REPLAY} "${BLOB}" --input "${FIXTURES}/pandas_index.csv" --output /dev/null
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES
   "pandas_index.csv: comma-delimited, header row at line 1, index column \\(not read\\); 40 steps")
  message(FATAL_ERROR "summary of pandas_index.csv: rc ${rc}, '${err}'")
endif()

# The ambiguous layouts are refused with what to pass, and leave no output.
foreach(case "pandas_named_index.csv|pass --index-column"
             "pandas_default_names_no_index.csv|pass --header to read it as a header row")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 pattern)
  execute_process(COMMAND ${REPLAY} "${BLOB}" --input "${FIXTURES}/${name}"
    --output "${WORK_DIR}/refused.csv" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "^flipnet-replay: error: [^\n]*${name}:1: [^\n]*${pattern}"
     OR EXISTS "${WORK_DIR}/refused.csv")
    message(FATAL_ERROR "${name}: rc ${rc}, '${err}'")
  endif()
endforeach()

# Episodes: the marker resets the window exactly there. Actions before it are those of a replay
# from the start; after it, those of a fresh replay of the following rows, which differ from
# the same rows' actions without a reset (the test could not fail otherwise).
replay(first_half "${WORK_DIR}/rows_0_20.csv")
replay(second_half_fresh "${WORK_DIR}/rows_20_40.csv")
string(LENGTH "${first_half}" first_length)
string(SUBSTRING "${reference}" ${first_length} -1 second_half_continued)
if(second_half_fresh STREQUAL second_half_continued)
  message(FATAL_ERROR "rows 20-39 give the same actions with and without a reset")
endif()
replay(numpy_episodes "${FIXTURES}/numpy_episodes.csv")
if(NOT numpy_episodes STREQUAL "# reset\n${first_half}# reset\n${second_half_fresh}")
  message(FATAL_ERROR "numpy_episodes.csv: not the two fresh episodes:\n${numpy_episodes}")
endif()
replay(pandas_episodes "${FIXTURES}/pandas_episodes.csv")
if(NOT pandas_episodes STREQUAL "${first_half}# reset\n${second_half_fresh}")
  message(FATAL_ERROR "pandas_episodes.csv: not the two fresh episodes:\n${pandas_episodes}")
endif()

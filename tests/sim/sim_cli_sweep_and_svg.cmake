# A sweep prints one markdown row per level and the JSON one entry per level; --svg writes a
# well-formed-looking SVG (the in-process test parses it fully) with one polyline per series.
# Variables: SIM, WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${SIM}" --controller lqr --baseline-controller lqr --plant lane-keeping
  --noise gaussian:1 --sweep 0,0.05,0.2 --runs 2 --json "${WORK_DIR}/sweep.json"
  --svg "${WORK_DIR}/sweep.svg"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sweep: exit status ${rc}: ${err}")
endif()
string(REGEX MATCHALL "\n\\| [0-9.]+ \\| [^\n]+ \\|" level_rows "${out}")
list(LENGTH level_rows row_count)
if(NOT row_count EQUAL 3 OR NOT out MATCHES "\\| level \\| model cost ± sd \\| model AF \\| baseline cost \\| baseline AF \\| AF ratio \\| cost ratio \\|")
  message(FATAL_ERROR "sweep table: ${row_count} rows in '${out}'")
endif()
if(NOT out MATCHES "gaussian \\(sweep\\)" OR NOT err MATCHES "wrote .*sweep.svg")
  message(FATAL_ERROR "sweep heading or notes: '${out}' '${err}'")
endif()
file(READ "${WORK_DIR}/sweep.json" json)
string(JSON level_count LENGTH "${json}" levels)
string(JSON last GET "${json}" levels 2 noise spec)
if(NOT level_count EQUAL 3 OR NOT last STREQUAL "gaussian:0.2")
  message(FATAL_ERROR "JSON levels: ${level_count}, last '${last}'")
endif()
file(READ "${WORK_DIR}/sweep.svg" svg)
string(REGEX MATCHALL "<polyline " polylines "${svg}")
list(LENGTH polylines polyline_count)
if(NOT svg MATCHES "^<\\?xml [^\n]*\n<svg xmlns=\"http://www.w3.org/2000/svg\"" OR NOT svg MATCHES "</svg>\n$"
   OR NOT polyline_count EQUAL 6)
  message(FATAL_ERROR "SVG: ${polyline_count} polylines")
endif()

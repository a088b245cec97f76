# flipnet-dbc as a user meets it: the listing of a production file, one message by name and by
# id, a malformed file stopping with FILE:LINE and status 1, warnings on stderr and --strict.
# Variables: DBC_TOOL, FIXTURES, WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run_tool)
  execute_process(COMMAND "${DBC_TOOL}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
    ERROR_VARIABLE err)
  set(rc "${rc}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

# expect(WHAT CONDITION...): the condition as if() takes it, unquoted.
function(expect what)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "${what}\nrc: ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
endfunction()

run_tool("${FIXTURES}/tesla_can.dbc")
expect("listing exits 0" rc EQUAL 0)
string(FIND "${out}" "tesla_can.dbc: 44 messages, 572 signals, 11 nodes" at)
expect("listing starts with the summary" at GREATER -1)
string(REGEX MATCH "DAS_steeringAngleRequest +6\\|15@0\\+ +6\\.\\.8 +uint15 +0\\.1 +-1638\\.35" row "${out}")
expect("a Motorola signal's row: layout, bits, type and scaling" row)
string(FIND "${err}" "warning: " at)
expect("tesla_can.dbc's stale VAL_ is a warning on stderr" at GREATER -1)

run_tool("${FIXTURES}/tesla_can.dbc" --message 0x488)
expect("--message by id" rc EQUAL 0)
string(FIND "${out}" "0x488  DAS_steeringControl  4 bytes  CAN  no cycle  from NEO" at)
expect("--message shows the header" at EQUAL 0)
string(FIND "${out}" "16384 = ZERO_ANGLE" at)
expect("--message shows value descriptions" at GREATER -1)

run_tool("${FIXTURES}/tesla_can.dbc" --message DAS_steeringControl --quiet)
string(LENGTH "${err}" err_length)
expect("--message by name, --quiet" rc EQUAL 0 AND err_length EQUAL 0)

run_tool("${FIXTURES}/tesla_can.dbc" --message NoSuchMessage)
expect("unknown message: status 1" rc EQUAL 1)
string(FIND "${err}" "flipnet-dbc: error: ${FIXTURES}/tesla_can.dbc: no message named or with id 'NoSuchMessage'" at)
expect("unknown message: named" at GREATER -1)

run_tool("${FIXTURES}/mazda_2017.dbc" --strict -q)
expect("--strict with warnings: status 1" rc EQUAL 1)
run_tool("${FIXTURES}/ESR.dbc" --strict)
expect("--strict without warnings: status 0" rc EQUAL 0)

file(WRITE "${WORK_DIR}/bad.dbc" "BU_: ECU\nBO_ 100 Msg: 8 ECU\n SG_ Sig : 0|8@1+ (1,0) [0|255] \"\" ECU\nBO_ 100 Twice: 8 ECU\n")
run_tool("${WORK_DIR}/bad.dbc")
expect("malformed file: status 1" rc EQUAL 1)
string(FIND "${err}" "flipnet-dbc: error: ${WORK_DIR}/bad.dbc:4: message id 100 is already used by 'Msg' at line 2 (near '100')" at)
expect("malformed file: FILE:LINE message" at GREATER -1)
string(LENGTH "${out}" out_length)
expect("malformed file: nothing listed" out_length EQUAL 0)

run_tool("${WORK_DIR}/missing.dbc")
expect("missing file: status 1" rc EQUAL 1)

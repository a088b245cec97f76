# One golden case through the user's path: flipnet-export CHECKPOINT [ARGS] -> flipnet-replay
# OBSERVATIONS -> compare with PyTorch's actions. Variables: EXPORT, REPLAY, COMPARE, SOURCE_DIR,
# WORK_DIR, NAME, CHECKPOINT, ARGS (|-separated), OBSERVATIONS, EXPECTED, TOLERANCE.
string(REPLACE "|" ";" ARGS "${ARGS}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(blob "${WORK_DIR}/${NAME}.flip")
set(actions "${WORK_DIR}/${NAME}.actions.csv")
execute_process(COMMAND "${EXPORT}" "${CHECKPOINT}" -o "${blob}" --force ${ARGS}
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "flipnet-export failed (${rc})")
endif()
execute_process(COMMAND "${REPLAY}" "${blob}" --input "${OBSERVATIONS}" --output "${actions}" --force
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "flipnet-replay failed (${rc})")
endif()
execute_process(COMMAND "${COMPARE}" "${actions}" "${EXPECTED}" "${TOLERANCE}"
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "actions differ from PyTorch's beyond ${TOLERANCE}")
endif()

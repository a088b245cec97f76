# One golden case through the user's path: flipnet-export CHECKPOINT [ARGS] -> flipnet-replay
# OBSERVATIONS -> compare with PyTorch's actions. Variables: EXPORT, REPLAY, COMPARE, SOURCE_DIR,
# WORK_DIR, NAME, CHECKPOINT, ARGS (|-separated), OBSERVATIONS, EXPECTED, TOLERANCE, and
# optionally SHIPPED: a committed blob the export must reproduce byte for byte.
# REPLAY and COMPARE may start with an emulator's words (cmake/target_runner.cmake), "|"-joined.
string(REPLACE "|" ";" ARGS "${ARGS}")
string(REPLACE "|" ";" REPLAY "${REPLAY}")
string(REPLACE "|" ";" COMPARE "${COMPARE}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(blob "${WORK_DIR}/${NAME}.flip")
set(actions "${WORK_DIR}/${NAME}.actions.csv")
execute_process(COMMAND "${EXPORT}" "${CHECKPOINT}" -o "${blob}" --force ${ARGS}
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "flipnet-export failed (${rc})")
endif()
if(DEFINED SHIPPED)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${blob}" "${SHIPPED}"
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${SHIPPED} is not what flipnet-export makes of ${CHECKPOINT} today")
  endif()
endif()
execute_process(COMMAND ${REPLAY} "${blob}" --input "${OBSERVATIONS}" --output "${actions}" --force
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "flipnet-replay failed (${rc})")
endif()
execute_process(COMMAND ${COMPARE} "${actions}" "${EXPECTED}" "${TOLERANCE}"
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "actions differ from PyTorch's beyond ${TOLERANCE}")
endif()

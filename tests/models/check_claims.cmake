# The claims models/README.md makes for one task, measured with flipnet-sim on the shipped blobs:
# at each noise level of CLAIM_LEVELS, FlipNet's action fluctuation is at least AF_RATIO times
# lower than the MLP's at a cost within COST_RATIO of it; and without noise each network's cost is
# within LQR_MARGIN of the LQR's. Variables: SIM, SOURCE_DIR, WORK_DIR, TASK, RUNS, CLAIM_LEVELS
# (comma-separated), AF_RATIO, COST_RATIO, LQR_MARGIN.
file(MAKE_DIRECTORY "${WORK_DIR}")
set(folder "${SOURCE_DIR}/models/${TASK}")

function(run_sim json)
  execute_process(COMMAND "${SIM}" --plant ${TASK} --runs ${RUNS} --seed 1 --quiet --force
    --json "${json}" ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "flipnet-sim ${ARGN} failed (${rc}): ${err}")
  endif()
endfunction()

run_sim("${WORK_DIR}/noise.json" --model "${folder}/flipnet.flip" --baseline "${folder}/mlp.flip"
  --noise uniform:0 --sweep ${CLAIM_LEVELS})
file(READ "${WORK_DIR}/noise.json" report)
string(JSON level_count LENGTH "${report}" levels)
math(EXPR last "${level_count} - 1")
foreach(i RANGE ${last})
  string(JSON noise GET "${report}" levels ${i} noise spec)
  string(JSON af GET "${report}" levels ${i} ratios action_fluctuation_baseline_over_model)
  string(JSON cost GET "${report}" levels ${i} ratios cost_model_over_baseline)
  if(NOT af MATCHES "^[0-9.eE+-]+$" OR NOT cost MATCHES "^[0-9.eE+-]+$")
    message(FATAL_ERROR "${TASK} at ${noise}: the ratios are not numbers (${af}, ${cost})")
  endif()
  message(STATUS "${TASK} noise ${noise}: MLP/FlipNet action fluctuation ${af}, FlipNet/MLP cost ${cost}")
  if(af LESS ${AF_RATIO})
    message(FATAL_ERROR "${TASK} at ${noise}: FlipNet is only ${af}x smoother than the MLP (claim: ${AF_RATIO}x)")
  endif()
  if(cost GREATER ${COST_RATIO})
    message(FATAL_ERROR "${TASK} at ${noise}: FlipNet's cost is ${cost} of the MLP's (claim: at most ${COST_RATIO})")
  endif()
endforeach()

foreach(net flipnet mlp)
  run_sim("${WORK_DIR}/${net}-lqr.json" --model "${folder}/${net}.flip" --baseline-controller lqr
    --noise none)
  file(READ "${WORK_DIR}/${net}-lqr.json" report)
  string(JSON cost GET "${report}" ratios cost_model_over_baseline)
  if(NOT cost MATCHES "^[0-9.eE+-]+$")
    message(FATAL_ERROR "${TASK}: the cost ratio against LQR is not a number (${cost})")
  endif()
  message(STATUS "${TASK} without noise: ${net} cost / LQR cost ${cost}")
  if(cost GREATER ${LQR_MARGIN})
    message(FATAL_ERROR "${TASK}: ${net} without noise costs ${cost} of the LQR's (claim: at most ${LQR_MARGIN})")
  endif()
endforeach()

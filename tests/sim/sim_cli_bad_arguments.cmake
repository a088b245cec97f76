# Bad command lines stop flipnet-sim with a non-zero exit and a message naming the problem, and
# write nothing; an existing output is never replaced without --force. Variables: SIM, BLOB,
# BLOB_DIR (the blobs of make_sim_test_blobs), WORK_DIR.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
include("${CMAKE_CURRENT_LIST_DIR}/../support/cli_test.cmake")

function(expect_failure name pattern)
  expect_cli_failure(NAME ${name} MATCHES "^flipnet-sim: error: .*${pattern}"
    COMMAND "${SIM}" ${ARGN} --json "${WORK_DIR}/${name}.json"
    NOT_WRITTEN "${WORK_DIR}/${name}.json")
endfunction()

set(lqr --controller lqr)
expect_failure(unknown_plant "--plant: unknown plant 'pendulum' \\(known: double-integrator, lane-keeping\\)"
  ${lqr} --plant pendulum)
expect_failure(no_plant "--plant is required" ${lqr})
expect_failure(bad_noise_kind "--noise: unknown noise 'pink:0.1'" ${lqr} --plant lane-keeping --noise pink:0.1)
expect_failure(negative_noise "--noise: the amplitude in 'uniform:-1' is negative"
  ${lqr} --plant lane-keeping --noise uniform:-1)
expect_failure(nan_noise "--noise: the amplitude in 'gaussian:nan' is not a finite number"
  ${lqr} --plant lane-keeping --noise gaussian:nan)
expect_failure(steps_0 "--steps: 0 is out of range \\(2 to" ${lqr} --plant lane-keeping --steps 0)
expect_failure(steps_1 "--steps: 1 is out of range" ${lqr} --plant lane-keeping --steps 1)
expect_failure(steps_text "--steps: not a whole number: 'ten'" ${lqr} --plant lane-keeping --steps ten)
expect_failure(runs_0 "--runs: 0 is out of range" ${lqr} --plant lane-keeping --runs 0)
expect_failure(negative_seed "--seed: not a whole number: '-1'" ${lqr} --plant lane-keeping --seed -1)
expect_failure(bad_sweep "--sweep: amplitude -0.1 is negative" ${lqr} --plant lane-keeping --sweep 0,-0.1)
expect_failure(initial_state_count "--initial-state: 3 values given, plant lane-keeping has 2 states"
  ${lqr} --plant lane-keeping --initial-state 1,2,3)
expect_failure(no_controller "pass --model MODEL.flip or --controller lqr" --plant lane-keeping)
expect_failure(two_controllers "--model and --controller exclude each other"
  --model "${BLOB}" ${lqr} --plant double-integrator)
expect_failure(unknown_controller "--controller: unknown controller 'pid' \\(known: lqr\\)"
  --controller pid --plant double-integrator)
expect_failure(two_baselines "--baseline and --baseline-controller exclude each other"
  ${lqr} --plant double-integrator --baseline "${BLOB}" --baseline-controller lqr)
expect_failure(unknown_flag "--frobnicate" ${lqr} --plant double-integrator --frobnicate)
expect_failure(missing_model "no_such_model.flip: No such file or directory"
  --model "${WORK_DIR}/no_such_model.flip" --plant double-integrator)
expect_failure(missing_baseline "no_such_baseline.flip"
  ${lqr} --baseline "${WORK_DIR}/no_such_baseline.flip" --plant double-integrator)
file(WRITE "${WORK_DIR}/garbage.flip" "this is not a blob, not even close to one...................")
expect_failure(garbage_model "garbage.flip: .*bad magic" --model "${WORK_DIR}/garbage.flip"
  --plant double-integrator)
expect_failure(obs_dim_mismatch "flipnet_3x1.flip: the model takes obs_dim 3, plant lane-keeping observes 2 \\(obs_lateral_offset_m, obs_heading_error_deg\\)"
  --model "${BLOB_DIR}/flipnet_3x1.flip" --plant lane-keeping)
expect_failure(action_dim_mismatch "mlp_2x2.flip: the model gives action_dim 2, plant double-integrator takes 1"
  --model "${BLOB_DIR}/mlp_2x2.flip" --plant double-integrator)
expect_failure(baseline_dim_mismatch "flipnet_3x1.flip: the model takes obs_dim 3"
  --model "${BLOB}" --baseline "${BLOB_DIR}/flipnet_3x1.flip" --plant double-integrator)
expect_failure(same_output_twice "--json and --csv name the same file"
  ${lqr} --plant double-integrator --csv "${WORK_DIR}/same_output_twice.json")

# An existing output: refused up front (before any run) and left as it was; --force replaces it.
file(WRITE "${WORK_DIR}/kept.json" "precious\n")
execute_process(COMMAND "${SIM}" ${lqr} --plant double-integrator --json "${WORK_DIR}/kept.json"
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
file(READ "${WORK_DIR}/kept.json" kept)
if(rc EQUAL 0 OR NOT err MATCHES "kept.json: exists; pass --force to replace it"
   OR NOT kept STREQUAL "precious\n")
  message(FATAL_ERROR "existing output: rc ${rc}, '${err}', now '${kept}'")
endif()
execute_process(COMMAND "${SIM}" ${lqr} --plant double-integrator --json "${WORK_DIR}/kept.json"
  --force --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
file(READ "${WORK_DIR}/kept.json" replaced)
if(NOT rc EQUAL 0 OR NOT replaced MATCHES "\"plant\": \"double-integrator\"")
  message(FATAL_ERROR "--force: rc ${rc}, '${err}'")
endif()

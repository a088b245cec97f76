# Exporter tests: unit tests (test_export, Catch2) and command-line tests of flipnet-export.
if(NOT TARGET flipnet_export)
  return()
endif()

add_library(flipnet_export_test_models STATIC torch_fixtures.cc)
target_compile_definitions(flipnet_export_test_models PRIVATE ${FLIPNET_TEST_DEFINITIONS})
target_link_libraries(flipnet_export_test_models PRIVATE Catch2::Catch2 flipnet_port_linux)
target_link_libraries(flipnet_export_test_models PUBLIC flipnet_test_models flipnet_export
  flipnet_aligned_bytes)
target_compile_options(flipnet_export_test_models PRIVATE ${FLIPNET_WARNINGS})

add_executable(test_export
  test_activation_names_accept_pytorch_spelling.cc
  test_blob_writer_layout_crc_and_reproducibility.cc
  test_c_array_header.cc
  test_detection_finds_each_arch_prefix_and_norm.cc
  test_fft_matches_direct_dft.cc
  test_gops_config_is_checked_against_weights.cc
  test_gops_fixtures_export.cc
  test_inconsistent_flags_are_errors.cc
  test_model_limits_refuse_by_name.cc
  test_reference_policy_follows_semantics.cc
  test_runtime_follows_reference_on_exported_blobs.cc
  test_self_test_vector.cc
  test_sequential_gaps_and_unsupported_layers.cc
  test_spectral_kernel_matches_full_transforms.cc
  test_spectral_norm_fold_matches_hand_computation.cc
  test_stochastic_heads_export_their_mean.cc
  test_whole_modules_and_wrapped_checkpoints_export.cc
)
target_link_libraries(test_export PRIVATE flipnet_export_test_models flipnet_number_text
  flipnet_catch_main)
target_compile_options(test_export PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_export PRIVATE ${FLIPNET_TEST_DEFINITIONS})
catch_discover_tests(test_export TEST_PREFIX "export.")

# The CAN binding through the exporter and the runtime (tests/export/fixtures/binding.dbc).
add_executable(test_can_binding
  can_binding_fixture.cc
  test_can_binding_allocates_nothing.cc
  test_can_binding_carries_dbc_names.cc
  test_can_binding_encodes_action_frames.cc
  test_can_binding_export_rules.cc
  test_can_binding_names_are_validated.cc
  test_can_binding_receives_golden_frames.cc
  test_can_binding_records_are_validated.cc
)
target_link_libraries(test_can_binding PRIVATE flipnet_export_test_models flipnet_allocation_counter
                      flipnet_catch_main)
target_compile_options(test_can_binding PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_can_binding PRIVATE ${FLIPNET_TEST_DEFINITIONS})
catch_discover_tests(test_can_binding TEST_PREFIX "export.can_binding.")

add_executable(make_test_checkpoint make_test_checkpoint.cc)
target_link_libraries(make_test_checkpoint PRIVATE flipnet_export_test_models)

# --- Command-line tests --------------------------------------------------------------------
# Each runs in cli/; fixtures (checkpoints, a garbage file, a first blob) are made by setup tests.
set(cli ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli})
file(WRITE ${cli}/garbage.bin "this is not a checkpoint, nor a blob: just some text, long enough to fill a blob header\n")
set(exporter $<TARGET_FILE:flipnet-export>)
set(gops_runs ${FLIPNET_THIRD_PARTY_FIXTURES}/gops)  # the real GOPS runs

function(export_cli name)
  cmake_parse_arguments(T "" "EXPECT;FIXTURE" "ARGS;NEEDS" ${ARGN})
  add_test(NAME "export_cli.${name}" COMMAND ${exporter} ${T_ARGS} WORKING_DIRECTORY ${cli})
  set_tests_properties("export_cli.${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${T_EXPECT}")
  if(T_NEEDS)
    set_tests_properties("export_cli.${name}" PROPERTIES FIXTURES_REQUIRED "${T_NEEDS}")
  endif()
  if(T_FIXTURE)
    set_tests_properties("export_cli.${name}" PROPERTIES FIXTURES_SETUP "${T_FIXTURE}")
  endif()
endfunction()

# A bad input: the message must match, and (second test) the exit status must be non-zero.
function(export_cli_error name)
  cmake_parse_arguments(T "" "EXPECT" "ARGS;NEEDS" ${ARGN})
  export_cli("${name}" EXPECT "flipnet-export: error: .*${T_EXPECT}" ARGS ${T_ARGS} NEEDS ${T_NEEDS})
  add_test(NAME "export_cli.${name}.exit_status" COMMAND ${exporter} ${T_ARGS}
           WORKING_DIRECTORY ${cli})
  set_tests_properties("export_cli.${name}.exit_status" PROPERTIES WILL_FAIL TRUE)
  if(T_NEEDS)
    set_tests_properties("export_cli.${name}.exit_status" PROPERTIES FIXTURES_REQUIRED "${T_NEEDS}")
  endif()
endfunction()

foreach(kind flipnet2d flipnet-d2 flipnet1d lipsnet mlp)
  add_test(NAME "export_cli.make_${kind}"
           COMMAND make_test_checkpoint ${cli}/${kind}.safetensors ${kind})
  set_tests_properties("export_cli.make_${kind}" PROPERTIES FIXTURES_SETUP cli_checkpoints)
endforeach()

export_cli("export_flipnet" EXPECT "wrote flipnet2d.flip: flipnet .*obs_len 4"
  ARGS flipnet2d.safetensors -o flipnet2d.flip --activation gelu --force
  NEEDS cli_checkpoints FIXTURE cli_blob)
export_cli("inspect" EXPECT "LayerNorm.*self-test +7 steps.*pass.*arena [0-9]+ bytes.*source_sha256=[0-9a-f]+"
  ARGS --inspect flipnet2d.flip NEEDS cli_blob)
# The window at episode start: gymnasium's padding_type names, the short history, the warning
# when the checkpoint's window convention is left to the defaults.
export_cli("window_left_to_the_defaults_is_a_warning"
  EXPECT "warning: --window-order and --window-pad not given: .*using --window-order oldest-first --window-pad first \\(gymnasium FrameStackObservation's defaults"
  ARGS flipnet2d.safetensors -o flipnet2d-defaults.flip --activation gelu --force NEEDS cli_checkpoints)
foreach(pad first reset zero short)
  export_cli("window_pad_${pad}" EXPECT "wrote flipnet2d-${pad}.flip"
    ARGS flipnet2d.safetensors -o flipnet2d-${pad}.flip --activation gelu --window-order newest-first
         --window-pad ${pad} --force
    NEEDS cli_checkpoints FIXTURE cli_window_${pad})
endforeach()
add_test(NAME "export_cli.window_pad_reset_is_first_byte_for_byte"
  COMMAND ${CMAKE_COMMAND} -E compare_files flipnet2d-reset.flip flipnet2d-first.flip
  WORKING_DIRECTORY ${cli})
set_tests_properties("export_cli.window_pad_reset_is_first_byte_for_byte" PROPERTIES
  FIXTURES_REQUIRED "cli_window_reset;cli_window_first")
export_cli("inspect_window_pad_reset"
  EXPECT "window +newest-first, padding first \\(the first observation repeated; gymnasium padding_type \"reset\"\\)"
  ARGS --inspect flipnet2d-reset.flip NEEDS cli_window_reset)
export_cli("inspect_window_pad_zero"
  EXPECT "window +newest-first, padding zeros \\(zero network inputs; gymnasium padding_type \"zero\"\\)"
  ARGS --inspect flipnet2d-zero.flip NEEDS cli_window_zero)
export_cli("inspect_window_pad_short"
  EXPECT "window +newest-first, padding short \\(only the rows received; rfft2 zero-fills the rest after the norm\\)"
  ARGS --inspect flipnet2d-short.flip NEEDS cli_window_short)
export_cli_error("unknown_window_pad" EXPECT "--window-pad: unknown value 'ones' \\(expected zeros\\|first\\|short\\|zero\\|reset\\)"
  ARGS flipnet2d.safetensors -o x.flip --activation gelu --window-pad ones NEEDS cli_checkpoints)

export_cli("c_array_from_a_blob" EXPECT "wrote flipnet2d.h"
  ARGS flipnet2d.flip -o flipnet2d.h --c-array flipnet2d_model --force NEEDS cli_blob FIXTURE cli_header)
add_test(NAME "export_cli.c_array_content" COMMAND ${CMAKE_COMMAND} -E cat ${cli}/flipnet2d.h)
set_tests_properties("export_cli.c_array_content" PROPERTIES FIXTURES_REQUIRED cli_header
  PASS_REGULAR_EXPRESSION "alignas\\(16\\) static const unsigned char flipnet2d_model\\[\\] = {.*flipnet2d_model_size = [0-9]+u;")
export_cli("export_lipsnet_with_defaults" EXPECT "wrote lipsnet.flip: lipsnet"
  ARGS lipsnet.safetensors -o lipsnet.flip --force NEEDS cli_checkpoints)
export_cli("export_1_d_flipnet_with_obs_len" EXPECT "wrote flipnet1d.flip: flipnet .*obs_len 6"
  ARGS flipnet1d.safetensors -o flipnet1d.flip --activation relu --obs-len 6 --force NEEDS cli_checkpoints)
export_cli("export_a_gops_run" EXPECT "wrote pendulum.flip: mlp .*prefix 'policy.'.*action_dim 1"
  ARGS ${gops_runs}/ddpg_gym_pendulum -o pendulum.flip --force)
# A run as GOPS publishes it: only the best-return snapshot apprfunc_<N>_opt.pkl.
add_test(NAME export_cli.make_opt_only_run COMMAND ${CMAKE_COMMAND} -E copy
         ${gops_runs}/ddpg_gym_pendulum/config.json ${cli}/opt_only_run/config.json)
add_test(NAME export_cli.make_opt_only_run_apprfunc COMMAND ${CMAKE_COMMAND} -E copy
         ${gops_runs}/ddpg_gym_pendulum/apprfunc/apprfunc_8000.pkl
         ${cli}/opt_only_run/apprfunc/apprfunc_8000_opt.pkl)
set_tests_properties(export_cli.make_opt_only_run export_cli.make_opt_only_run_apprfunc
                     PROPERTIES FIXTURES_SETUP cli_opt_only_run)
export_cli("export_a_gops_run_with_only_opt_files"
  EXPECT "note: GOPS run: read apprfunc_8000_opt.pkl, the highest N of 1 best-return snapshot.*\nflipnet-export: wrote opt.flip: mlp .*prefix 'policy.'"
  ARGS opt_only_run -o opt.flip --force NEEDS cli_opt_only_run)
set(torch_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/torch)
export_cli("export_a_wrapped_training_checkpoint"
  EXPECT "note: took the state dict under key 'actor/state_dict'.*\nflipnet-export: wrote wrapped.flip: mlp"
  ARGS ${torch_fixtures}/actor_critic_checkpoint.pt -o wrapped.flip --force --activation tanh)
export_cli("export_with_key" EXPECT "note: took the state dict under key 'pi_b' \\(--key\\)"
  ARGS ${torch_fixtures}/two_policies_checkpoint.pt -o key.flip --force --activation tanh --key pi_b)
export_cli_error("wrapped_checkpoint_with_two_policies" EXPECT "several state dicts hold a policy: 'pi_a', 'pi_b'; choose one with --key NAME"
  ARGS ${torch_fixtures}/two_policies_checkpoint.pt -o x.flip --activation tanh)
export_cli("export_a_whole_module" EXPECT "note: read the whole module \\(torch.nn.modules.container Sequential\\).*wrote module.flip: mlp"
  ARGS ${torch_fixtures}/dropout_mlp_module.pt -o module.flip --force FIXTURE cli_module_blob)
export_cli("inspect_shows_the_entry_read" EXPECT "0: 3 -> 8  relu.*source_entry=whole module \\(torch.nn.modules.container Sequential\\)"
  ARGS --inspect module.flip NEEDS cli_module_blob)
export_cli("export_a_gops_stochastic_policy"
  EXPECT "note: stochastic head: exported the mean: the first 2 of the 4 outputs of 'policy.policy.4'.*TanhGaussDistribution.mode\\(\\)\\)\nflipnet-export: wrote dsac.flip: mlp"
  ARGS ${torch_fixtures}/gops_dsac_mlp_shared -o dsac.flip --force)
export_cli_error("gauss_distribution_without_output_map" EXPECT "GaussDistribution.mode\\(\\) clamps the mean.*--output-map none"
  ARGS ${torch_fixtures}/gops_sac_mlp_separated -o x.flip)
export_cli_error("iteration_file_that_does_not_exist" EXPECT "apprfunc_1.pkl"
  ARGS ${gops_runs}/ddpg_gym_pendulum -o x.flip --iteration-file apprfunc_1.pkl)

export_cli_error("no_arguments" EXPECT "no checkpoint given")
export_cli_error("missing_checkpoint" EXPECT "no_such_file.pt" ARGS no_such_file.pt -o x.flip)
export_cli_error("garbage_checkpoint" EXPECT "garbage.bin" ARGS garbage.bin -o x.flip)
export_cli_error("existing_output_without_force" EXPECT "flipnet2d.flip already exists; pass --force"
  ARGS flipnet2d.safetensors -o flipnet2d.flip --activation gelu NEEDS cli_blob)
export_cli_error("device_output_is_never_replaced" EXPECT "/dev/null is not a regular file"
  ARGS flipnet2d.safetensors -o /dev/null --force --activation gelu NEEDS cli_checkpoints)
export_cli_error("missing_o_flag" EXPECT "pass -o" ARGS flipnet2d.safetensors NEEDS cli_checkpoints)
export_cli_error("unknown_arch" EXPECT "--arch: unknown value 'cnn'"
  ARGS mlp.safetensors -o x.flip --arch cnn NEEDS cli_checkpoints)
export_cli_error("unknown_activation" EXPECT "--activation: unknown activation 'swish'"
  ARGS mlp.safetensors -o x.flip --activation swish NEEDS cli_checkpoints)
export_cli("pytorch_activation_names" EXPECT "wrote torch_names.flip: mlp"
  ARGS mlp.safetensors -o torch_names.flip --force --activation nn.LeakyReLU --output-activation torch.nn.Tanh
  NEEDS cli_checkpoints)
export_cli_error("leaky_relu_with_another_slope" EXPECT "--activation: activation 'LeakyReLU\\(0.2\\)' is not supported .*negative_slope 0.01"
  ARGS mlp.safetensors -o x.flip --activation "LeakyReLU(0.2)" NEEDS cli_checkpoints)
export_cli_error("unknown_option" EXPECT "--frobnicate" ARGS mlp.safetensors -o x.flip --frobnicate)
export_cli_error("action_low_without_action_high" EXPECT "--action-low needs --action-high"
  ARGS mlp.safetensors -o x.flip --activation relu --action-low -1,-1 NEEDS cli_checkpoints)
export_cli_error("fft_with_arch_mlp" EXPECT "--fft applies only to FlipNet.*--arch mlp"
  ARGS mlp.safetensors -o x.flip --arch mlp --fft 2d NEEDS cli_checkpoints)
export_cli_error("norm_with_fft_1d" EXPECT "--norm layer conflicts with --fft 1d"
  ARGS flipnet1d.safetensors -o x.flip --fft 1d --norm layer NEEDS cli_checkpoints)
export_cli_error("output_map_limits_without_limits" EXPECT "--output-map limits needs action limits"
  ARGS flipnet2d.safetensors -o x.flip --activation gelu --output-map limits NEEDS cli_checkpoints)
export_cli_error("wrong_obs_scale_count" EXPECT "--obs-scale has 2 values.*obs_dim 3"
  ARGS mlp.safetensors -o x.flip --activation relu --obs-scale 1,2 NEEDS cli_checkpoints)
export_cli_error("flipnet_without_activation" EXPECT "FlipNet.py has no default hidden activation"
  ARGS flipnet2d.safetensors -o x.flip NEEDS cli_checkpoints)
export_cli_error("ambiguous_fft_shape" EXPECT "fits both.*--fft"
  ARGS flipnet-d2.safetensors -o x.flip --activation gelu NEEDS cli_checkpoints)
export_cli_error("1_d_kernel_without_obs_len" EXPECT "pass --obs-len"
  ARGS flipnet1d.safetensors -o x.flip --activation gelu NEEDS cli_checkpoints)
export_cli_error("c_array_to_a_non_header" EXPECT "must end in .h"
  ARGS mlp.safetensors -o x.flip --c-array model NEEDS cli_checkpoints)
export_cli_error("bad_c_array_name" EXPECT "not a usable C identifier"
  ARGS mlp.safetensors -o x.h --c-array 9lives NEEDS cli_checkpoints)
export_cli_error("inspect_garbage" EXPECT "garbage.bin: not a valid FlipNet blob: not a FlipNet blob \\(bad magic\\)"
  ARGS --inspect garbage.bin)
export_cli_error("inspect_with_extra_arguments" EXPECT "--inspect takes only the blob"
  ARGS --inspect flipnet2d.flip -o y.flip NEEDS cli_blob)

# --- The CAN binding on the command line (fixtures/binding.dbc; mlp.safetensors: 3 in, 2 out) ---
set(dbc ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/binding.dbc)
set(bind --activation relu --dbc ${dbc})
set(good_obs --obs Temperature,AverageRadius,WheelRaw)
set(good_act --act Torque,SteerRequest.Steer)
export_cli("bind_can_signals" EXPECT "wrote bound.flip: mlp"
  ARGS mlp.safetensors -o bound.flip --force ${bind} ${good_obs} ${good_act}
       --e2e WheelSpeeds:0x1234 --e2e SteerRequest:321:2 --rx-timeout-ms ExampleMessage:250
  NEEDS cli_checkpoints FIXTURE cli_bound_blob)
export_cli("inspect_shows_the_binding"
  EXPECT "CAN binding \\(4 messages, 5 signals\\):\n  message 0  WheelSpeeds  id 0x120 standard CAN  rx  8 bytes  cycle 10 ms  timeout 30 ms  E2E P05 DataID 0x1234 header byte 0 max delta 1\n    obs\\[2\\]  WheelRaw  24\\|16@1\\+ integer  \\(1,0\\) \\[0\\|65535\\]\n  message 1  ExampleMessage  id 0x1F0 standard CAN  rx  8 bytes  cycle 100 ms  timeout 250 ms  no E2E\n    obs\\[0\\]  Temperature  0\\|12@0- integer  \\(0.01,250\\).*message 3  SteerRequest  id 0x413 standard CAN  tx  8 bytes  cycle 20 ms  E2E P05 DataID 0x0141 header byte 0 max delta 2\n    act\\[1\\]  Steer  24\\|16@1- integer.*IO +offset"
  ARGS --inspect bound.flip NEEDS cli_bound_blob)
export_cli_error("bind_obs_count_differs_from_obs_dim" EXPECT "--obs names 2 signals but the model has obs_dim 3"
  ARGS mlp.safetensors -o x.flip ${bind} --obs Temperature,WheelRaw ${good_act} NEEDS cli_checkpoints)
export_cli_error("bind_unknown_signal" EXPECT "--act item 1: .*binding.dbc: no signal 'Torq' in any message"
  ARGS mlp.safetensors -o x.flip ${bind} ${good_obs} --act Torq,Steer NEEDS cli_checkpoints)
export_cli_error("bind_ambiguous_signal" EXPECT "signal 'Status' is in 2 messages; name one of WheelSpeeds.Status, NoCycle.Status"
  ARGS mlp.safetensors -o x.flip ${bind} --obs Temperature,AverageRadius,Status ${good_act} NEEDS cli_checkpoints)
export_cli_error("bind_multiplexed_signal" EXPECT "binding.dbc:31: signal 'Muxed.PageA' is multiplexed"
  ARGS mlp.safetensors -o x.flip ${bind} --obs Temperature,AverageRadius,PageA ${good_act} NEEDS cli_checkpoints)
export_cli_error("bind_signal_with_a_defect" EXPECT "--obs item 3: .*binding.dbc:39: signal .TooLong. .*does not fit message .Short."
  ARGS mlp.safetensors -o x.flip ${bind} --obs Temperature,AverageRadius,TooLong ${good_act} NEEDS cli_checkpoints)
export_cli_error("bind_message_both_received_and_sent" EXPECT "message 'WheelSpeeds' .*binding.dbc:14\\) would be both received"
  ARGS mlp.safetensors -o x.flip ${bind} ${good_obs} --act Torque,WheelSpeeds.Status NEEDS cli_checkpoints)
export_cli_error("bind_e2e_on_unknown_message" EXPECT "--e2e Nope: .*binding.dbc: no message named or with id 'Nope'"
  ARGS mlp.safetensors -o x.flip ${bind} ${good_obs} ${good_act} --e2e Nope:1 NEEDS cli_checkpoints)
export_cli_error("bind_e2e_header_under_a_signal" EXPECT "binding.dbc:12: signal 'ExampleMessage.Temperature' \\(bytes 0-2\\) overlaps the E2E header"
  ARGS mlp.safetensors -o x.flip ${bind} ${good_obs} ${good_act} --e2e ExampleMessage:7 NEEDS cli_checkpoints)
export_cli_error("bind_receive_message_without_cycle_time" EXPECT "message 'NoCycle' .*binding.dbc:18\\) is received .*has no GenMsgCycleTime; .*--rx-timeout-ms NoCycle:MS"
  ARGS mlp.safetensors -o x.flip ${bind} --obs Temperature,AverageRadius,Pressure ${good_act} NEEDS cli_checkpoints)
export_cli_error("bind_obs_without_dbc" EXPECT "--obs binds CAN signals: it needs --dbc FILE"
  ARGS mlp.safetensors -o x.flip --activation relu ${good_obs} NEEDS cli_checkpoints)
export_cli_error("bind_dbc_without_act" EXPECT "--dbc needs both --obs and --act"
  ARGS mlp.safetensors -o x.flip ${bind} ${good_obs} NEEDS cli_checkpoints)

include(bounded_models.cmake)

# The ECU control loop (runtime/control): unit tests with a fake bus and an injected clock
# (loop_fixture.h), on a blob exported at build time from the shipped lane-keeping checkpoints
# with fixtures/loop_test.dbc.
if(NOT TARGET flipnet-export OR NOT TARGET flipnet_dbc)
  return()
endif()

set(control_dir ${CMAKE_CURRENT_BINARY_DIR}/blobs)
set(control_dbc ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/loop_test.dbc)
set(control_binding --dbc ${control_dbc} --obs LateralError,HeadingError --act SteerRequest
    --e2e LK_Lateral:0x1100:3 --e2e LK_SteerCmd:0x1200)
set(lk ${PROJECT_SOURCE_DIR}/models/lane-keeping)
add_custom_command(OUTPUT ${control_dir}/flipnet.flip ${control_dir}/mlp.flip
                   ${control_dir}/unbound.flip
  COMMAND ${CMAKE_COMMAND} -E make_directory ${control_dir}
  COMMAND flipnet-export ${lk}/flipnet.pt -o ${control_dir}/flipnet.flip --force --fft 2d
          --activation gelu --window-order newest-first --window-pad first ${control_binding}
  COMMAND flipnet-export ${lk}/mlp.pt -o ${control_dir}/mlp.flip --force --arch mlp
          --activation gelu --output-activation tanh ${control_binding}
  COMMAND flipnet-export ${lk}/mlp.pt -o ${control_dir}/unbound.flip --force --arch mlp
          --activation gelu --output-activation tanh
  DEPENDS ${FLIPNET_EXPORT_DEPENDS} ${control_dbc} ${lk}/flipnet.pt ${lk}/mlp.pt
  COMMENT "flipnet-export: the control loop test blobs"
  VERBATIM)
add_custom_target(control_test_blobs ALL
  DEPENDS ${control_dir}/flipnet.flip ${control_dir}/mlp.flip ${control_dir}/unbound.flip)
# For tests/ecu and tests/hil, which run flipnet-ecu on them.
set(FLIPNET_CONTROL_TEST_BLOBS ${control_dir} PARENT_SCOPE)

add_executable(test_control
  loop_fixture.cc
  test_supervisor_transitions.cc
  test_loop_warms_up_then_runs_the_policy.cc
  test_loop_faults_give_the_safe_action.cc
  test_deadline_misses_and_overruns.cc
  test_status_frame_matches_the_dbc.cc
  test_histogram_ring_and_safe_action.cc
  test_loop_allocates_nothing.cc
  test_loop_config_and_drain.cc
)
add_dependencies(test_control control_test_blobs)
target_compile_options(test_control PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_control PRIVATE ${FLIPNET_TEST_DEFINITIONS}
  FLIPNET_LOOP_TEST_FLIPNET_BLOB="${control_dir}/flipnet.flip"
  FLIPNET_LOOP_TEST_MLP_BLOB="${control_dir}/mlp.flip"
  FLIPNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(test_control PRIVATE flipnet_control flipnet_dbc flipnet_aligned_bytes
  flipnet_port_linux flipnet_allocation_counter flipnet_catch_main Threads::Threads)
# Label "runtime": runtime/control's own tests, which the memcheck preset runs under valgrind.
catch_discover_tests(test_control TEST_PREFIX "control." PROPERTIES LABELS runtime)

# The runtime: C++17, no exceptions, no RTTI, no OS header, no heap after init.
add_library(flipnet_runtime STATIC
  status.cc
  crc32.cc
  blob_view.cc
  model.cc
  activation.cc
  dense_layer.cc
  packed_layer.cc
  packed_mlp.cc
  inverse_fft_fold.cc
  kernels/kernel_set.cc
  kernels/portable_kernels.cc
  real_fft.cc
  real_fft_direct.cc
  real_fft_bluestein.cc
  real_fft_factored.cc
  spectral_window.cc
  temporal_window.cc
  input_stage.cc
  lipschitz_head.cc
  policy.cc
  can/can_frame.cc
  can/signal_layout.cc
  can/signal_bits.cc
  can/signal_scaling.cc
  can/signal_codec.cc
  can/crc16.cc
  can/e2e_profile05.cc
  can/io_binding.cc
  can/observation_slots.cc
  can/action_frames.cc
)
target_include_directories(flipnet_runtime PUBLIC ${PROJECT_SOURCE_DIR})
# A portable x86-64 build carries AVX2+FMA and AVX-512 kernels too, in their own file with its own flags,
# handed out only on CPUs that have them (runtime/kernels/kernel_set.cc). With FLIPNET_NATIVE the
# whole build targets the machine, and the portable kernels are native already; without
# FLIPNET_KERNEL_DISPATCH every machine runs the same SSE2 code (and rounds the same way).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND FLIPNET_KERNEL_DISPATCH
   AND NOT FLIPNET_NATIVE)
  target_sources(flipnet_runtime PRIVATE kernels/avx2_kernels.cc kernels/avx512_kernels.cc)
  set_source_files_properties(kernels/avx2_kernels.cc PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=fast")
  set_source_files_properties(kernels/avx512_kernels.cc PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mfma;-ffp-contract=fast")
  target_compile_definitions(flipnet_runtime PRIVATE FLIPNET_HAVE_X86_KERNELS)
endif()
target_compile_options(flipnet_runtime PRIVATE ${FLIPNET_WARNINGS} -fno-exceptions -fno-rtti)
# Eigen must never allocate: with EIGEN_NO_MALLOC any Eigen heap call asserts (builds without
# NDEBUG); the allocation-counting tests prove it in every build.
target_compile_definitions(flipnet_runtime PUBLIC EIGEN_MPL2_ONLY)
target_compile_definitions(flipnet_runtime PRIVATE EIGEN_NO_MALLOC)
target_link_libraries(flipnet_runtime PUBLIC Eigen3::Eigen kissfft::kissfft-float)

# The ECU control loop (docs/ecu.md): supervisor, deadline grid, safe action, status frame and
# statistics around the policy and the CAN binding. Same rules as the runtime: no OS header, no
# heap after init; the port supplies the clock and the bus through runtime/control/can_transport.h.
add_library(flipnet_control STATIC
  control/ecu_state.cc
  control/supervisor.cc
  control/period_schedule.cc
  control/safe_action.cc
  control/status_frame.cc
  control/latency_histogram.cc
  control/loop_statistics.cc
  control/input_check.cc
  control/control_loop.cc
)
target_include_directories(flipnet_control PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_control PRIVATE ${FLIPNET_WARNINGS} -fno-exceptions -fno-rtti)
target_link_libraries(flipnet_control PUBLIC flipnet_runtime)

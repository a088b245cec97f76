# Google Benchmark microbenchmarks of the runtime's kernels and whole steps (microbench/README.md).
# The models are built in memory through the exporter's library, so the host tools must be on.
if(NOT TARGET flipnet_export)
  message(STATUS "flipnet-rt: microbench/ needs the exporter library (FLIPNET_BUILD_TOOLS): not built")
  return()
endif()

add_executable(flipnet_benchmarks
  main.cc
  run_reporter.cc
  benchmark_models.cc
  full_recompute_filter.cc
  folded_filter.cc
  filter_benchmarks.cc
  fft_benchmarks.cc
  dense_benchmarks.cc
  packed_layer_benchmarks.cc
  activation_benchmarks.cc
  lipschitz_benchmarks.cc
  policy_benchmarks.cc
  obs_len_sweep_benchmarks.cc
)
target_compile_options(flipnet_benchmarks PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(flipnet_benchmarks PRIVATE FLIPNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# KISS FFT directly: the full-recompute reference filter (full_recompute_filter.h) runs it itself.
target_link_libraries(flipnet_benchmarks PRIVATE flipnet_export flipnet_aligned_bytes flipnet_port_linux
                      kissfft::kissfft-float benchmark::benchmark)

if(FLIPNET_BUILD_TESTS)
  # Every benchmark family still builds its model, passes its check against the reference and
  # runs, for a few iterations: the cheetah shape of the filter families and of the obs_len sweep
  # (obs_len 128 and obs_dim 348 spend seconds in their double-precision self-test), every dense
  # shape, FFT length, activation and slope, each kernel set on a packed layer, LipsNet and the
  # committed models.
  add_test(NAME microbench.each_benchmark_family_checks_its_result_and_runs
    COMMAND flipnet_benchmarks --benchmark_min_time=0.01
      "--benchmark_filter=obs_dim:17/obs_len:16$|ObsLen/obs_len:16$|BM_RealFft|BM_Dense|BM_PackedLayer/in:32/|BM_Activation|BM_LipsNet|BM_PolicyStep/")
  set_tests_properties(microbench.each_benchmark_family_checks_its_result_and_runs PROPERTIES
    LABELS microbench TIMEOUT 120)
endif()

add_executable(test_can
  test_can_frame_lengths_and_ids.cc
  test_signal_layout_validation.cc
  test_signal_golden_vectors.cc
  test_signal_bits_round_trip_every_position.cc
  test_signal_scaling_rounds_and_clamps.cc
  test_signal_scaling_fits_float32.cc
  test_codec_matches_canmatrix_reference.cc
  test_crc16_check_value.cc
  test_e2e_profile05.cc
  test_can_codec_allocates_nothing.cc
)
target_compile_options(test_can PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_can PRIVATE ${FLIPNET_TEST_DEFINITIONS})
target_link_libraries(test_can PRIVATE flipnet::can flipnet_allocation_counter flipnet_catch_main)
# "can." prefixes every test so `ctest -R can` selects exactly these; label "runtime" as the
# runtime's own tests, which the memcheck preset runs under valgrind.
catch_discover_tests(test_can TEST_PREFIX "can." PROPERTIES LABELS runtime)

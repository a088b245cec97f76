# The sensor side of a CAN binding, shared by the two peers that send sensor frames to an ECU:
# flipnet-latency --can and flipnet-plant. The runtime's codec and E2E only, so it cross-compiles
# with flipnet-latency.
add_library(flipnet_can_peer STATIC sensor_frames.cc)
target_include_directories(flipnet_can_peer PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_can_peer PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_can_peer PUBLIC flipnet::can)

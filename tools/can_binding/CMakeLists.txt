# The CAN binding's flags (--dbc, --obs, --act, --e2e, --rx-timeout-ms) and the rules that tie a
# DBC signal to the runtime's layout and a message to its E2E header (docs/can-binding.md): one
# library, so the exporter binds a blob and flipnet-plant reads the bus by the same rules.
add_library(flipnet_can_binding STATIC
  can_binding_flags.cc
  can_bound_signal.cc
  can_e2e_binding.cc
)
target_include_directories(flipnet_can_binding PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(flipnet_can_binding PRIVATE ${FLIPNET_WARNINGS})
target_link_libraries(flipnet_can_binding PUBLIC flipnet_dbc flipnet::can)

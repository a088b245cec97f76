# Machine-checked real-time rules (docs/realtime-rules.md).
#
# Rules 1 and 2 on the sources and on the static libraries' symbols: host scripts (python3 and
# the toolchain's nm, CMAKE_NM, which reads the target's objects in a cross build too).
# The C++ compiler builds the checkers' own rule-breaking objects (check_the_checkers.py).
if(NOT CMAKE_NM)
  find_program(CMAKE_NM nm)
endif()
if(NOT CMAKE_OBJDUMP)
  find_program(CMAKE_OBJDUMP objdump)
endif()
set(rt_python /usr/bin/python3)
set(rt_libraries $<TARGET_FILE:flipnet_runtime> $<TARGET_FILE:flipnet_can> $<TARGET_FILE:flipnet_control>)
set(rt_symbol_flags --nm ${CMAKE_NM} --objdump ${CMAKE_OBJDUMP})
if(FLIPNET_SANITIZE)
  list(APPEND rt_symbol_flags --sanitized)  # the objects call __asan_* and __ubsan_* too
endif()
add_test(NAME realtime.runtime_includes_no_os_header
  COMMAND ${rt_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_includes.py
    ${PROJECT_SOURCE_DIR}/runtime)
add_test(NAME realtime.runtime_sources_have_no_throw_try_or_catch
  COMMAND ${rt_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_no_exceptions.py
    ${PROJECT_SOURCE_DIR}/runtime)
add_test(NAME realtime.runtime_libraries_call_no_os_heap_lock_time_or_io_function
  COMMAND ${rt_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_symbols.py ${rt_symbol_flags}
    --rule os ${rt_libraries})
add_test(NAME realtime.runtime_libraries_reference_no_exception_or_rtti_symbol
  COMMAND ${rt_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_runtime_symbols.py ${rt_symbol_flags}
    --rule exceptions ${rt_libraries})
# Each checker run on sources and objects made to break its rule: it must refuse every one.
add_test(NAME realtime.checkers_refuse_rule_breaking_code
  COMMAND ${rt_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_the_checkers.py
    --cxx ${CMAKE_CXX_COMPILER} --nm ${CMAKE_NM} --objdump ${CMAKE_OBJDUMP} --work ${CMAKE_CURRENT_BINARY_DIR}/checkers)
# The layering (docs/architecture.md): every include edge between source folders is in the doc's
# table, and the table is the measured graph, without a cycle.
add_test(NAME layering.include_edges_follow_docs_architecture
  COMMAND ${rt_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.include_edges_follow_docs_architecture PROPERTIES
  LABELS layering TIMEOUT 60)
set_tests_properties(realtime.runtime_includes_no_os_header
  realtime.runtime_sources_have_no_throw_try_or_catch
  realtime.runtime_libraries_call_no_os_heap_lock_time_or_io_function
  realtime.runtime_libraries_reference_no_exception_or_rtti_symbol
  realtime.checkers_refuse_rule_breaking_code PROPERTIES LABELS realtime TIMEOUT 60)

# Rules 3 and 4: flipnet-ecu's loop in process (ecu_loop_run.h), with the heap call counter.
# Host build only: under qemu-user the page faults getrusage counts are the emulator's own
# (translating code, growing its caches), and its timing is not the target's.
if(NOT TARGET flipnet_ecu OR CMAKE_CROSSCOMPILING)
  return()
endif()
add_executable(test_realtime
  sensor_feed.cc
  ecu_loop_run.cc
  test_ecu_loop_long_run_is_clean.cc
  test_ecu_loop_counters_see_violations.cc
)
target_compile_options(test_realtime PRIVATE ${FLIPNET_WARNINGS})
target_compile_definitions(test_realtime PRIVATE ${FLIPNET_TEST_DEFINITIONS})
target_link_libraries(test_realtime PRIVATE flipnet_ecu flipnet_heap_call_counter flipnet_catch_main)
catch_discover_tests(test_realtime TEST_PREFIX "realtime." PROPERTIES LABELS realtime TIMEOUT 120)

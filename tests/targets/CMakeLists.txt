# What a target build promises about its programs (docs/targets.md): they are built for the
# target's architecture, the size report covers the runtime and the firmware, and with
# FLIPNET_STATIC_FIRMWARE they need no shared library but glibc's.
if(NOT TARGET flipnet-ecu OR NOT TARGET flipnet-replay OR NOT TARGET flipnet-latency)
  return()
endif()
if(NOT CMAKE_READELF)
  find_program(CMAKE_READELF readelf)
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(machine "AArch64")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  set(machine "ARM")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(machine "Advanced Micro Devices X86-64")
else()
  set(machine "")
endif()
set(programs "$<TARGET_FILE:flipnet-ecu>|$<TARGET_FILE:flipnet-replay>|$<TARGET_FILE:flipnet-latency>")
add_test(NAME targets.firmware_is_built_for_the_target_and_links_only_what_it_declares
  COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} "-DPROGRAMS=${programs}"
    "-DMACHINE=${machine}" -DSTATIC_FIRMWARE=${FLIPNET_STATIC_FIRMWARE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware_elf.cmake)
if(FLIPNET_SIZE_REPORT)
  add_test(NAME targets.size_report_names_the_runtime_and_the_firmware
    COMMAND ${CMAKE_COMMAND} -DREPORT=${FLIPNET_SIZE_REPORT}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size_report.cmake)
endif()

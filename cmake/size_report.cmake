# The size report (docs/targets.md): text, data and bss of the runtime and port libraries and of
# the firmware, measured with the target's binutils `size` and written to
# <build>/size-report.md by every build that makes flipnet-ecu.
if(NOT TARGET flipnet-ecu)
  return()
endif()
if(NOT CMAKE_SIZE)
  find_program(CMAKE_SIZE size)
endif()
if(NOT CMAKE_SIZE)
  message(STATUS "flipnet-rt: no binutils size: no size report")
  return()
endif()
set(FLIPNET_SIZE_REPORT ${PROJECT_BINARY_DIR}/size-report.md)
add_custom_command(OUTPUT ${FLIPNET_SIZE_REPORT}
  COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DOUTPUT=${FLIPNET_SIZE_REPORT}
    -DTARGET_NAME=${CMAKE_SYSTEM_PROCESSOR} -DCOMPILER=${CMAKE_CXX_COMPILER}
    -DSTATIC_FIRMWARE=${FLIPNET_STATIC_FIRMWARE}
    "-DFILES=$<TARGET_FILE:flipnet_runtime>|$<TARGET_FILE:flipnet_can>|$<TARGET_FILE:flipnet_control>|$<TARGET_FILE:flipnet_port_linux>|$<TARGET_FILE:flipnet-ecu>"
    -P ${PROJECT_SOURCE_DIR}/cmake/write_size_report.cmake
  DEPENDS flipnet_runtime flipnet_can flipnet_control flipnet_port_linux flipnet-ecu
    ${PROJECT_SOURCE_DIR}/cmake/write_size_report.cmake
  COMMENT "size report: ${FLIPNET_SIZE_REPORT}"
  VERBATIM)
add_custom_target(size_report ALL DEPENDS ${FLIPNET_SIZE_REPORT})

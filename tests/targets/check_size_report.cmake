# The size report has a row, with three sizes, for the runtime library and for flipnet-ecu, and
# the firmware's text is larger than the runtime's (it links it). Variable: REPORT.
file(READ "${REPORT}" report)
foreach(file libflipnet_runtime.a libflipnet_can.a libflipnet_control.a libflipnet_port_linux.a flipnet-ecu)
  string(REGEX MATCH "\\| ${file} \\| ([0-9]+) \\| ([0-9]+) \\| ([0-9]+) \\|" row "${report}")
  if(NOT row)
    message(FATAL_ERROR "${REPORT} has no row for ${file}:\n${report}")
  endif()
  set(text_${file} ${CMAKE_MATCH_1})
endforeach()
if(NOT text_flipnet-ecu GREATER text_libflipnet_runtime.a)
  message(FATAL_ERROR "flipnet-ecu's text (${text_flipnet-ecu}) is not above the runtime's "
                      "(${text_libflipnet_runtime.a}):\n${report}")
endif()

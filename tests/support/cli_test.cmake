# The check every command-line test driver (tests/*/*_cli*.cmake, run with cmake -P) makes of a
# bad command line: it fails, with the exit status asked for or else any but 0, its stderr
# matches, and it leaves nothing behind.
#
# expect_cli_failure(NAME name MATCHES regex COMMAND command args...
#                    [EXIT_CODE n] [TIMEOUT seconds] [NO_STDOUT] [NOT_WRITTEN paths...])
# NO_STDOUT: stdout must be empty; NOT_WRITTEN: none of these paths may exist afterwards.
function(expect_cli_failure)
  cmake_parse_arguments(PARSE_ARGV 0 arg "NO_STDOUT" "NAME;MATCHES;EXIT_CODE;TIMEOUT"
    "COMMAND;NOT_WRITTEN")
  set(timeout)
  if(DEFINED arg_TIMEOUT)
    set(timeout TIMEOUT ${arg_TIMEOUT})
  endif()
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE rc ERROR_VARIABLE err
    OUTPUT_VARIABLE out ${timeout})
  if(DEFINED arg_EXIT_CODE)
    if(NOT rc EQUAL arg_EXIT_CODE)
      message(FATAL_ERROR
        "${arg_NAME}: exit status '${rc}', expected ${arg_EXIT_CODE} (stderr: ${err})")
    endif()
  elseif(rc EQUAL 0)
    message(FATAL_ERROR "${arg_NAME}: exit status 0, expected a failure")
  endif()
  if(NOT err MATCHES "${arg_MATCHES}")
    message(FATAL_ERROR "${arg_NAME}: message '${err}' does not match '${arg_MATCHES}'")
  endif()
  if(arg_NO_STDOUT AND NOT out STREQUAL "")
    message(FATAL_ERROR "${arg_NAME}: printed a report anyway: ${out}")
  endif()
  foreach(path IN LISTS arg_NOT_WRITTEN)
    if(EXISTS "${path}")
      message(FATAL_ERROR "${arg_NAME}: wrote ${path} anyway")
    endif()
  endforeach()
endfunction()

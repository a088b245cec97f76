# A tool run on one hostile input generated at test time, under a time and memory budget
# (support/bounded_run.py checks it; docs/hardening.md lists the limits these tests hold).
#
# flipnet_add_bounded_test(NAME name GENERATOR script CASE case INPUT file
#                          (EXPECT_ERROR regex | EXPECT_SUCCESS) [OUTPUTS files...]
#                          [SECONDS 20] [MEMORY_MIB 1024] COMMAND command args...)
# `python3 GENERATOR CASE WORK/INPUT` makes the input; @INPUT@ and @WORK@ in COMMAND are its path
# and the test's own folder. A sanitizer build checks peak resident size instead of capping the
# address space (ASan reserves terabytes of it) and allows 5 times the seconds.
function(flipnet_add_bounded_test)
  # A cross build runs its programs under an emulator, whose own address space the cap would
  # count; the host build holds the limits for the same code.
  if(CMAKE_CROSSCOMPILING)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 0 arg "EXPECT_SUCCESS"
    "NAME;GENERATOR;CASE;INPUT;EXPECT_ERROR;SECONDS;MEMORY_MIB" "OUTPUTS;COMMAND")
  if(NOT DEFINED arg_SECONDS)
    set(arg_SECONDS 20)
  endif()
  if(NOT DEFINED arg_MEMORY_MIB)
    set(arg_MEMORY_MIB 1024)
  endif()
  # The regex goes to the command as one word: a ';' in it (as in "; the limit is") would split
  # a CMake list.
  if(arg_EXPECT_SUCCESS)
    set(outcome --expect-success)
  else()
    string(REPLACE ";" "\\;" regex "${arg_EXPECT_ERROR}")
    set(outcome --expect-error "${regex}")
  endif()
  set(limits --seconds ${arg_SECONDS} --memory-mib ${arg_MEMORY_MIB})
  if(FLIPNET_SANITIZE)
    math(EXPR seconds "${arg_SECONDS} * 5")
    set(limits --seconds ${seconds} --memory-mib ${arg_MEMORY_MIB} --no-address-limit)
  endif()
  set(outputs)
  foreach(output IN LISTS arg_OUTPUTS)
    list(APPEND outputs --output ${output})
  endforeach()
  add_test(NAME ${arg_NAME}
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/support/bounded_run.py
      --work ${CMAKE_CURRENT_BINARY_DIR}/bounded/${arg_NAME} --generator ${arg_GENERATOR}
      --case ${arg_CASE} --input ${arg_INPUT} ${outcome} ${outputs} ${limits}
      -- ${arg_COMMAND})
  set_tests_properties(${arg_NAME} PROPERTIES LABELS bounded TIMEOUT 300)
endfunction()

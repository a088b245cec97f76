# The style check can fail: run CHECKER on small trees planted in WORK (emptied first), each with
# a copy of STYLE (the repository's .clang-format), and expect
#   - a tree without sources to fail, saying so;
#   - a tree of well-formatted files to pass;
#   - the same tree plus one misformatted file to fail, naming that file;
#   - a misformatted file inside a build tree (a folder with a CMakeCache.txt) to be left out.
# Variables: CHECKER (check_style.cmake), CLANG_FORMAT, STYLE, WORK.
set(failures 0)

function(run_checker root out_result out_text)
  execute_process(COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${root}
    -P ${CHECKER} RESULT_VARIABLE result OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  set(${out_result} ${result} PARENT_SCOPE)
  set(${out_text} "${stdout}${stderr}" PARENT_SCOPE)
endfunction()

function(expect name root want_pass must_say)
  run_checker(${root} result text)
  set(ok TRUE)
  if(want_pass AND NOT result EQUAL 0)
    set(ok FALSE)
  elseif(NOT want_pass AND result EQUAL 0)
    set(ok FALSE)
  endif()
  if(must_say)
    string(FIND "${text}" "${must_say}" at)
    if(at EQUAL -1)
      set(ok FALSE)
    endif()
  endif()
  if(ok)
    message(STATUS "self-test: ${name}: right")
  else()
    if(want_pass)
      set(want "pass")
    else()
      set(want "fail")
    endif()
    message(STATUS "self-test: ${name}: WRONG (want ${want} saying '${must_say}', got exit "
      "${result}):\n${text}")
    math(EXPR failures "${failures} + 1")
    set(failures ${failures} PARENT_SCOPE)
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/tree/src)
configure_file(${STYLE} ${WORK}/tree/.clang-format COPYONLY)

expect("a tree without sources fails" ${WORK}/tree FALSE "no .cc or .h file found")

file(WRITE ${WORK}/tree/src/well_formatted.h "#pragma once\n\nint add(int a, int b);\n")
file(WRITE ${WORK}/tree/src/well_formatted.cc
  "#include \"src/well_formatted.h\"\n\nint add(int a, int b) {\n  return a + b;\n}\n")
expect("well-formatted files pass" ${WORK}/tree TRUE "2 files match")

file(MAKE_DIRECTORY ${WORK}/tree/build/generated)
file(WRITE ${WORK}/tree/build/CMakeCache.txt "")
file(WRITE ${WORK}/tree/build/generated/drifted.cc "int  sub( int a,int b ){return a-b;}\n")
expect("a misformatted file in a build tree is left out" ${WORK}/tree TRUE "2 files match")

file(WRITE ${WORK}/tree/src/drifted.cc "int  sub( int a,int b ){return a-b;}\n")
expect("a misformatted file fails, named" ${WORK}/tree FALSE "src/drifted.cc")

if(failures GREATER 0)
  message(FATAL_ERROR "self-test: ${failures} cases wrong")
endif()
message(STATUS "self-test: every case right")

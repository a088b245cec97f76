# The golden cases' manifest (tests/golden/manifest.json, written by generate.py), read at
# configure time by the golden tests and by the fuzzers' seed export.

# OUT: case INDEX's export_args (extra flipnet-export flags) as a CMake list.
function(flipnet_golden_export_args manifest index out)
  string(JSON arg_count LENGTH "${manifest}" ${index} export_args)
  set(args "")
  if(arg_count GREATER 0)
    math(EXPR last_arg "${arg_count} - 1")
    foreach(a RANGE ${last_arg})
      string(JSON value GET "${manifest}" ${index} export_args ${a})
      list(APPEND args "${value}")
    endforeach()
  endif()
  set(${out} "${args}" PARENT_SCOPE)
endfunction()

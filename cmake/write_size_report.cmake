# Writes the size report: one Markdown row per file with binutils `size` (Berkeley format) text,
# data and bss; an archive's row is the sum over its objects (`size -t`). Variables: SIZE,
# OUTPUT, TARGET_NAME, COMPILER, STATIC_FIRMWARE, FILES ("|"-separated).
string(REPLACE "|" ";" FILES "${FILES}")
# GCC's full version; clang knows only -dumpversion, which is already the full one.
execute_process(COMMAND ${COMPILER} -dumpfullversion OUTPUT_VARIABLE version
  RESULT_VARIABLE rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  execute_process(COMMAND ${COMPILER} -dumpversion OUTPUT_VARIABLE version
    OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
get_filename_component(compiler_name "${COMPILER}" NAME)
set(report "Size report for ${TARGET_NAME} (${compiler_name} ${version}, RelWithDebInfo")
if(STATIC_FIRMWARE)
  string(APPEND report ", FLIPNET_STATIC_FIRMWARE")
endif()
string(APPEND report "), bytes, from `${SIZE}`:\n\n| file | text | data | bss |\n|---|---:|---:|---:|\n")
foreach(file ${FILES})
  execute_process(COMMAND ${SIZE} -t "${file}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${SIZE} -t ${file} failed (${rc})")
  endif()
  # The last line is the total: text data bss dec hex [name].
  string(STRIP "${out}" out)
  string(REGEX REPLACE ".*\n" "" last "${out}")
  string(REGEX MATCH "^[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" matched "${last}")
  if(NOT matched)
    message(FATAL_ERROR "cannot read the size of ${file} from: ${last}")
  endif()
  get_filename_component(name "${file}" NAME)
  string(APPEND report "| ${name} | ${CMAKE_MATCH_1} | ${CMAKE_MATCH_2} | ${CMAKE_MATCH_3} |\n")
endforeach()
file(WRITE "${OUTPUT}" "${report}")

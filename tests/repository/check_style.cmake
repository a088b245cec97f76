# Every .cc and .h file under ROOT against ROOT/.clang-format (clang-format --dry-run -Werror).
# The files are found by walking the tree, not by asking git, so a plain copy of the repository
# is checked as fully as a clone; build trees (folders holding a CMakeCache.txt) and .git are left
# out. No file found, or no .clang-format, is a failure: the check never passes having read nothing.
# Variables: CLANG_FORMAT (the program), ROOT (the tree).
if(NOT CLANG_FORMAT OR NOT EXISTS "${CLANG_FORMAT}")
  message(FATAL_ERROR "check_style: no clang-format program (CLANG_FORMAT='${CLANG_FORMAT}')")
endif()
if(NOT IS_DIRECTORY "${ROOT}")
  message(FATAL_ERROR "check_style: ROOT '${ROOT}' is not a folder")
endif()
if(NOT EXISTS "${ROOT}/.clang-format")
  message(FATAL_ERROR "check_style: no .clang-format in ${ROOT}")
endif()

file(GLOB_RECURSE sources LIST_DIRECTORIES false "${ROOT}/*.cc" "${ROOT}/*.h")
file(GLOB_RECURSE caches LIST_DIRECTORIES false "${ROOT}/CMakeCache.txt")
set(skipped_folders "${ROOT}/.git")
foreach(cache IN LISTS caches)
  get_filename_component(folder "${cache}" DIRECTORY)
  list(APPEND skipped_folders "${folder}")
endforeach()
set(checked "")
foreach(source IN LISTS sources)
  set(keep TRUE)
  foreach(folder IN LISTS skipped_folders)
    string(FIND "${source}" "${folder}/" at)
    if(at EQUAL 0)
      set(keep FALSE)
      break()
    endif()
  endforeach()
  if(keep)
    list(APPEND checked "${source}")
  endif()
endforeach()
list(LENGTH checked count)
if(count EQUAL 0)
  message(FATAL_ERROR "check_style: no .cc or .h file found under ${ROOT}")
endif()

execute_process(COMMAND "${CLANG_FORMAT}" --style=file --dry-run -Werror ${checked}
  WORKING_DIRECTORY "${ROOT}" RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "check_style: clang-format found files that drift from ${ROOT}/.clang-format "
    "(above; fix with clang-format -i), ${count} files checked")
endif()
message(STATUS "check_style: ${count} files match ${ROOT}/.clang-format")

# The installed package, used as a firmware project uses it (docs/consuming.md): installs the
# build into WORK/prefix, configures and builds tests/package/consumer against that prefix alone
# (same generator, compiler and toolchain file as the build), runs the consumer on a shipped blob
# and requires its actions to be the very text flipnet-replay of the build prints for the same
# observations. Along the way: the package's CMake files name no path of the source or build
# tree, the prefix holds headers only where the package puts them, and the consumer links KISS
# FFT as the build does (the static firmware: from the package; otherwise Debian's shared one).
# Variables: BUILD_DIR, CONFIG, SOURCE_DIR, CONSUMER_SOURCE, WORK, GENERATOR, MAKE_PROGRAM,
# CXX_COMPILER, LAUNCHER, TOOLCHAIN (empty in a native build), BUILD_TYPE, RUNNER and REPLAY
# ("|"-joined; the emulator's words, then flipnet-replay for REPLAY), BLOB, OBSERVATIONS,
# READELF, STATIC_FIRMWARE.
string(REPLACE "|" ";" RUNNER "${RUNNER}")
string(REPLACE "|" ";" REPLAY "${REPLAY}")
set(prefix ${WORK}/prefix)
set(build ${WORK}/build)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

set(config_flag "")
if(CONFIG)
  set(config_flag --config ${CONFIG})
endif()
run("cmake --install ${BUILD_DIR}" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
    ${config_flag})

# The package is relocatable: its CMake files compute the prefix from where they lie.
file(GLOB_RECURSE package_files ${prefix}/*.cmake)
set(config_file "")
foreach(file IN LISTS package_files)
  file(READ ${file} text)
  foreach(tree ${SOURCE_DIR} ${BUILD_DIR})
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names ${tree}: the installed package depends on the tree it was built in")
    endif()
  endforeach()
  if(file MATCHES "/flipnetConfig\\.cmake$")
    set(config_file ${file})
  endif()
endforeach()
if(NOT config_file)
  message(FATAL_ERROR "no flipnetConfig.cmake under ${prefix}: ${package_files}")
endif()
# Headers: the project's own, under include/runtime and include/ports, and no source file.
file(GLOB_RECURSE installed RELATIVE ${prefix} ${prefix}/include/*)
foreach(file IN LISTS installed)
  if(NOT file MATCHES "^include/(runtime|ports)/.*\\.h$")
    message(FATAL_ERROR "${prefix}/${file}: not a public header of the package")
  endif()
endforeach()

set(toolchain_flag "")
if(TOOLCHAIN)
  set(toolchain_flag -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()
set(launcher_flag "")
if(LAUNCHER)
  set(launcher_flag -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
set(make_flag "")
if(MAKE_PROGRAM)
  set(make_flag -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${build} -G ${GENERATOR}
    ${toolchain_flag} ${make_flag} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher_flag}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
message(STATUS "${output}")
get_filename_component(expected_dir ${config_file} DIRECTORY)
file(STRINGS ${build}/CMakeCache.txt found_dir REGEX "^flipnet_DIR:")
if(NOT found_dir STREQUAL "flipnet_DIR:PATH=${expected_dir}")
  message(FATAL_ERROR "the consumer found another flipnet (${found_dir}), not ${expected_dir}")
endif()
run("building the consumer" ${CMAKE_COMMAND} --build ${build} --parallel 2 ${config_flag})

file(GLOB_RECURSE consumer ${build}/flipnet-consumer)
if(NOT consumer)
  message(FATAL_ERROR "no flipnet-consumer under ${build}")
endif()
if(READELF)
  run("${READELF} -d" ${READELF} -d ${consumer})
  string(FIND "${output}" "libkissfft" shared_kissfft)
  if(STATIC_FIRMWARE AND NOT shared_kissfft EQUAL -1)
    message(FATAL_ERROR "static firmware: the consumer needs a shared KISS FFT:\n${output}")
  elseif(NOT STATIC_FIRMWARE AND shared_kissfft EQUAL -1)
    message(FATAL_ERROR "the consumer links no shared KISS FFT, as the runtime does:\n${output}")
  endif()
endif()

execute_process(COMMAND ${RUNNER} ${consumer} ${BLOB} ${OBSERVATIONS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE actions ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "flipnet-consumer failed (${rc}): ${err}")
endif()
message(STATUS "${err}")
run("flipnet-replay" ${REPLAY} ${BLOB} --input ${OBSERVATIONS} --output ${WORK}/replay.csv --quiet)
file(READ ${WORK}/replay.csv reference)
file(WRITE ${WORK}/consumer.csv "${actions}")
string(REGEX MATCHALL "\n" rows "${reference}")
list(LENGTH rows row_count)
if(row_count EQUAL 0 OR NOT actions STREQUAL reference)
  message(FATAL_ERROR "the consumer's actions (${WORK}/consumer.csv) are not flipnet-replay's "
                      "(${WORK}/replay.csv)")
endif()
message(STATUS "${row_count} steps: the consumer's actions equal flipnet-replay's, digit for digit")

# flipnet-rt inside another project (tests/package/parent, add_subdirectory): configured twice,
# with a build type of the parent's and with none, it must build no program, test or
# microbenchmark and install nothing unless asked, leave the parent's CMAKE_BUILD_TYPE as it was,
# and write its files into its own binary folder, not the parent's.
# Variables: SOURCE_DIR, PARENT_SOURCE, WORK, GENERATOR, MAKE_PROGRAM, C_COMPILER, CXX_COMPILER,
# TOOLCHAIN (empty in a native build).
set(toolchain_flag "")
if(TOOLCHAIN)
  set(toolchain_flag -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()
set(make_flag "")
if(MAKE_PROGRAM)
  set(make_flag -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
file(REMOVE_RECURSE ${WORK})
foreach(parent_type MinSizeRel "")
  set(dir ${WORK}/type-${parent_type})
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${PARENT_SOURCE} -B ${dir} -G ${GENERATOR}
      ${toolchain_flag} ${make_flag} -DCMAKE_C_COMPILER=${C_COMPILER}
      -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DFLIPNET_SOURCE_DIR=${SOURCE_DIR}
      -DCMAKE_BUILD_TYPE=${parent_type}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the parent (CMAKE_BUILD_TYPE '${parent_type}') does not configure:\n${out}")
  endif()
  file(STRINGS ${dir}/CMakeCache.txt cache REGEX "^(CMAKE_BUILD_TYPE|FLIPNET_[A-Z_]+):")
  set(expected_CMAKE_BUILD_TYPE "${parent_type}")
  foreach(option TESTS TOOLS HOST_TOOLS MICROBENCH)
    set(expected_FLIPNET_BUILD_${option} OFF)
  endforeach()
  set(expected_FLIPNET_INSTALL OFF)
  foreach(name CMAKE_BUILD_TYPE FLIPNET_BUILD_TESTS FLIPNET_BUILD_TOOLS FLIPNET_BUILD_HOST_TOOLS
               FLIPNET_BUILD_MICROBENCH FLIPNET_INSTALL)
    set(seen "(not in the cache)")
    foreach(line IN LISTS cache)
      if(line MATCHES "^${name}:[A-Z]+=(.*)$")
        set(seen "'${CMAKE_MATCH_1}'")
      endif()
    endforeach()
    if(NOT seen STREQUAL "'${expected_${name}}'")
      message(FATAL_ERROR "parent with CMAKE_BUILD_TYPE '${parent_type}': ${name} is ${seen}, "
                          "expected '${expected_${name}}'")
    endif()
  endforeach()
  if(EXISTS ${dir}/target-emulator.txt OR NOT EXISTS ${dir}/flipnet/target-emulator.txt)
    message(FATAL_ERROR "flipnet-rt wrote target-emulator.txt outside its own binary folder ${dir}/flipnet")
  endif()
  message(STATUS "parent with CMAKE_BUILD_TYPE '${parent_type}': kept; flipnet-rt's libraries only")
endforeach()

# What a target build promises about its programs (docs/targets.md): they are built for the
# target's architecture, the size report covers the runtime and the firmware, and with
# FLIPNET_STATIC_FIRMWARE they need no shared library but glibc's.

# Every build type builds on every target: the host build configures the host and each cross
# target whose compiler is installed once per build type, and builds test_runtime there (the
# runtime and its tests; a whole build of each would take too long for CI). RelWithDebInfo is
# left out, as the presets build it; so is the sanitizer build, which would build the same again.
# GCC 12 for aarch64 crashes at -O3 on code that -O2 compiles fine, such as a vectorised
# std::fmax reduction over float data, so only building each type shows that it builds.
if(NOT CMAKE_CROSSCOMPILING AND NOT FLIPNET_SANITIZE)
  set(build_type_targets "host|")
  foreach(triple aarch64-linux-gnu arm-linux-gnueabihf)
    find_program(cross_compiler_${triple} ${triple}-g++)
    if(cross_compiler_${triple})
      list(APPEND build_type_targets "${triple}|${PROJECT_SOURCE_DIR}/toolchains/${triple}.cmake")
    else()
      message(STATUS "No ${triple}-g++: targets.every_build_type_builds.${triple} not registered")
    endif()
  endforeach()
  foreach(entry IN LISTS build_type_targets)
    string(REPLACE "|" ";" entry "${entry}")
    list(GET entry 0 name)
    list(LENGTH entry length)
    set(toolchain "")
    if(length GREATER 1)
      list(GET entry 1 toolchain)
    endif()
    add_test(NAME targets.every_build_type_builds.${name}
      COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
        -DWORK=${CMAKE_CURRENT_BINARY_DIR}/build_types/${name} -DTOOLCHAIN=${toolchain}
        "-DBUILD_TYPES=Debug|Release|MinSizeRel" -DBUILD_TARGETS=test_runtime
        -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} "-DGENERATOR=${CMAKE_GENERATOR}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_build_types_compile.cmake)
    set_tests_properties(targets.every_build_type_builds.${name} PROPERTIES
      LABELS targets PROCESSORS 2 TIMEOUT 1800)
  endforeach()
endif()

if(NOT TARGET flipnet-ecu OR NOT TARGET flipnet-replay OR NOT TARGET flipnet-latency)
  return()
endif()
if(NOT CMAKE_READELF)
  find_program(CMAKE_READELF readelf)
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(machine "AArch64")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  set(machine "ARM")
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(machine "Advanced Micro Devices X86-64")
else()
  set(machine "")
endif()
set(programs "$<TARGET_FILE:flipnet-ecu>|$<TARGET_FILE:flipnet-replay>|$<TARGET_FILE:flipnet-latency>")
add_test(NAME targets.firmware_is_built_for_the_target_and_links_only_what_it_declares
  COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} "-DPROGRAMS=${programs}"
    "-DMACHINE=${machine}" -DSTATIC_FIRMWARE=${FLIPNET_STATIC_FIRMWARE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware_elf.cmake)
if(FLIPNET_SIZE_REPORT)
  add_test(NAME targets.size_report_names_the_runtime_and_the_firmware
    COMMAND ${CMAKE_COMMAND} -DREPORT=${FLIPNET_SIZE_REPORT}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size_report.cmake)
endif()

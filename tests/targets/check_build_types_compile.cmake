# Configures SOURCE_DIR for one target (TOOLCHAIN, empty for the host) once per build type in
# BUILD_TYPES, each in WORK/<type> with tests on and warnings as errors, and builds BUILD_TARGETS
# there, with the flags a user who picks that build type gets.
# Variables: SOURCE_DIR, WORK, TOOLCHAIN, BUILD_TYPES and BUILD_TARGETS ("|"-separated), GENERATOR
# (the calling build's, so that nothing the machine lacks is asked for), LAUNCHER (optional, e.g.
# ccache).
string(REPLACE "|" ";" build_types "${BUILD_TYPES}")
string(REPLACE "|" ";" build_targets "${BUILD_TARGETS}")
if(NOT build_types OR NOT build_targets OR NOT GENERATOR)
  message(FATAL_ERROR "check_build_types_compile: BUILD_TYPES, BUILD_TARGETS and GENERATOR must name something")
endif()
set(toolchain_flag "")
set(target_name "the host")
if(TOOLCHAIN)
  set(toolchain_flag "--toolchain=${TOOLCHAIN}")
  get_filename_component(target_name "${TOOLCHAIN}" NAME_WE)
endif()
set(launcher_flags "")
if(LAUNCHER)
  set(launcher_flags -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${LAUNCHER})
endif()

foreach(type IN LISTS build_types)
  set(dir "${WORK}/${type}")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${dir} -G ${GENERATOR} ${toolchain_flag}
      -DCMAKE_BUILD_TYPE=${type} -DFLIPNET_WERROR=ON -DFLIPNET_BUILD_TESTS=ON ${launcher_flags}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${target_name}, ${type}: configure failed:\n${out}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${dir} --parallel 2 --target ${build_targets}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${target_name}, ${type}: building ${build_targets} failed:\n${out}")
  endif()
  message(STATUS "${target_name}, ${type}: ${build_targets} built")
endforeach()

# How a test runs a program built for the target: directly in a native build, under the
# toolchain's CMAKE_CROSSCOMPILING_EMULATOR (qemu-user, toolchains/) in a cross build. CTest puts
# the emulator in front of a test's own executable by itself; these are for the programs a test
# starts: a cmake -P script, or a test binary that spawns a tool.
#   flipnet_target_command(VAR target)  VAR = the command as one -D value for a script, the
#                                       emulator's words and the program joined by "|" (the
#                                       scripts split it with string(REPLACE "|" ";"))
#   FLIPNET_ON_TARGET_SHELL             the emulator's words joined by spaces, for a shell line
set(FLIPNET_ON_TARGET "")
if(CMAKE_CROSSCOMPILING)
  if(FLIPNET_BUILD_TESTS AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
    message(FATAL_ERROR "A cross build with tests needs CMAKE_CROSSCOMPILING_EMULATOR (qemu-user: "
                        "scripts/setup.sh --target <target>), or -DFLIPNET_BUILD_TESTS=OFF")
  endif()
  set(FLIPNET_ON_TARGET ${CMAKE_CROSSCOMPILING_EMULATOR})
endif()
string(JOIN " " FLIPNET_ON_TARGET_SHELL ${FLIPNET_ON_TARGET})
# For scripts that run this build's programs by hand (scripts/compare-targets.py): one line, the
# emulator's command (empty in a native build).
file(WRITE ${PROJECT_BINARY_DIR}/target-emulator.txt "${FLIPNET_ON_TARGET_SHELL}\n")

function(flipnet_target_command var target)
  string(JOIN "|" joined ${FLIPNET_ON_TARGET} "$<TARGET_FILE:${target}>")
  set(${var} "${joined}" PARENT_SCOPE)
endfunction()

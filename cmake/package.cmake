# The installed CMake package `flipnet` (docs/consuming.md): the libraries a firmware links, their
# public headers at the paths the sources include them by ("runtime/policy.h",
# "ports/linux/loaded_policy.h"), and flipnetConfig.cmake / flipnetConfigVersion.cmake, so that
# a firmware project writes find_package(flipnet 0.1 REQUIRED) and links flipnet::port_linux.
#
#   flipnet::runtime     runtime/, runtime/kernels/   blob, model, Policy::step
#   flipnet::can         runtime/can/                 signal codec, E2E, the blob's CAN binding
#   flipnet::control     runtime/control/             the ECU control loop
#   flipnet::port_linux  ports/linux/                 blob file, clock, SocketCAN, loop driver
#
# flipnet_heap_call_counter is not installed: it replaces malloc and operator new for a whole
# program, which only a measurement (flipnet-latency, the tests) may do.
include(CMakePackageConfigHelpers)

set(FLIPNET_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/flipnet CACHE STRING
    "Where the flipnet CMake package files are installed, below the prefix")
mark_as_advanced(FLIPNET_INSTALL_CMAKEDIR)

set_target_properties(flipnet_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(flipnet_can PROPERTIES EXPORT_NAME can)
set_target_properties(flipnet_control PROPERTIES EXPORT_NAME control)
set_target_properties(flipnet_port_linux PROPERTIES EXPORT_NAME port_linux)
set(flipnet_package_targets flipnet_runtime flipnet_can flipnet_control flipnet_port_linux)
# The static firmware compiles KISS FFT in (cmake/kissfft.cmake): its archive goes into the package
# as flipnet::kissfft, which the runtime links, so a consumer needs no KISS FFT of its own. Its
# headers stay out: nothing the package installs includes them.
if(FLIPNET_STATIC_FIRMWARE)
  set_target_properties(kissfft PROPERTIES EXPORT_NAME kissfft)
  set_property(TARGET kissfft PROPERTY INTERFACE_INCLUDE_DIRECTORIES
               $<BUILD_INTERFACE:${FLIPNET_KISSFFT_SOURCE_DIR}>)
  list(APPEND flipnet_package_targets kissfft)
endif()
# The archives of a sanitized build call the sanitizers' runtime, which a program then links.
if(FLIPNET_SANITIZE)
  target_link_options(flipnet_runtime INTERFACE
                      $<INSTALL_INTERFACE:-fsanitize=address,undefined;-fno-sanitize=vptr>)
endif()

install(TARGETS ${flipnet_package_targets} EXPORT flipnetTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT flipnetTargets NAMESPACE flipnet:: DESTINATION ${FLIPNET_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/flipnetConfig.cmake.in
  ${PROJECT_BINARY_DIR}/flipnetConfig.cmake
  INSTALL_DESTINATION ${FLIPNET_INSTALL_CMAKEDIR})
# Before 1.0 a minor version may change the API (semantic versioning's 0.y): find_package(flipnet
# 0.1) accepts 0.1.z only. From 1.0 on, the same major version.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(flipnet_compatibility SameMinorVersion)
else()
  set(flipnet_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flipnetConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${flipnet_compatibility})
install(FILES ${PROJECT_BINARY_DIR}/flipnetConfig.cmake ${PROJECT_BINARY_DIR}/flipnetConfigVersion.cmake
  DESTINATION ${FLIPNET_INSTALL_CMAKEDIR})

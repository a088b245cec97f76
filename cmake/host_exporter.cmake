# flipnet-export for the tests of a cross build. The exporter is a host tool (it needs libzip and
# OpenSSL, and the target never sees a checkpoint), so the target's tests export their blobs
# with a host build of it and run them on the target, as a deployment does. flipnet-export is
# then an imported target: -DFLIPNET_HOST_EXPORT=path names one already built, otherwise one is
# built here, in host-tools/, with the build machine's compiler.
#   FLIPNET_EXPORT_DEPENDS  what a custom command that runs flipnet-export must depend on
set(FLIPNET_EXPORT_DEPENDS flipnet-export)
if(NOT CMAKE_CROSSCOMPILING OR NOT FLIPNET_BUILD_TESTS OR TARGET flipnet-export)
  return()
endif()
set(FLIPNET_HOST_EXPORT "" CACHE FILEPATH
    "A host build's flipnet-export for the tests of this cross build (empty: build one in host-tools/)")
add_executable(flipnet-export IMPORTED GLOBAL)
if(FLIPNET_HOST_EXPORT)
  if(NOT EXISTS ${FLIPNET_HOST_EXPORT})
    message(FATAL_ERROR "FLIPNET_HOST_EXPORT: no file ${FLIPNET_HOST_EXPORT}")
  endif()
  set_target_properties(flipnet-export PROPERTIES IMPORTED_LOCATION ${FLIPNET_HOST_EXPORT})
  set(FLIPNET_EXPORT_DEPENDS ${FLIPNET_HOST_EXPORT})
  return()
endif()
include(ExternalProject)
set(host_dir ${PROJECT_BINARY_DIR}/host-tools)
set(host_export ${host_dir}/tools/export/flipnet-export)
# No toolchain file is passed on: this inner build is a native one.
ExternalProject_Add(flipnet_host_exporter
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${host_dir}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DFLIPNET_BUILD_TESTS=OFF -DFLIPNET_BUILD_MICROBENCH=OFF
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${host_dir} --target flipnet-export
  BUILD_BYPRODUCTS ${host_export}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON)
set_target_properties(flipnet-export PROPERTIES IMPORTED_LOCATION ${host_export})
set(FLIPNET_EXPORT_DEPENDS flipnet_host_exporter ${host_export})

# A firmware project of its own that uses flipnet-rt only as an installed package
# (docs/consuming.md): find_package, the namespaced targets, the headers at their include paths.
# tests/package/run_consumer.cmake configures it against a fresh install of the build.
cmake_minimum_required(VERSION 3.23...3.25)
project(flipnet_consumer LANGUAGES CXX)

find_package(flipnet 0.1 REQUIRED)

add_executable(flipnet-consumer consumer.cc)
target_compile_options(flipnet-consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
# port_linux brings control, can and runtime; can is named because consumer.cc uses it itself.
target_link_libraries(flipnet-consumer PRIVATE flipnet::port_linux flipnet::can)

# Every installed header compiles on its own, twice in one file, with nothing but the package's
# include directory: a public header that includes one the package left out fails here.
get_target_property(flipnet_include_dirs flipnet::runtime INTERFACE_INCLUDE_DIRECTORIES)
list(GET flipnet_include_dirs 0 flipnet_include_dir)
file(GLOB_RECURSE installed_headers RELATIVE ${flipnet_include_dir}
     ${flipnet_include_dir}/runtime/* ${flipnet_include_dir}/ports/*)
if(NOT installed_headers)
  message(FATAL_ERROR "no header of runtime/ or ports/ in ${flipnet_include_dir}")
endif()
set(header_sources "")
foreach(header IN LISTS installed_headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cc)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
  list(APPEND header_sources ${source})
endforeach()
add_library(installed_headers_compile_alone OBJECT ${header_sources})
target_link_libraries(installed_headers_compile_alone PRIVATE flipnet::port_linux)
list(LENGTH installed_headers header_count)
message(STATUS "flipnet_consumer: flipnet ${flipnet_VERSION} from ${flipnet_DIR}, ${header_count} headers")

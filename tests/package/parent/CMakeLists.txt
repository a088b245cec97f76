# A firmware project that builds flipnet-rt from source inside its own tree
# (add_subdirectory), configured by tests/package/check_subproject.cmake. FLIPNET_SOURCE_DIR: the
# flipnet-rt checkout.
cmake_minimum_required(VERSION 3.23...3.25)
project(flipnet_parent LANGUAGES C CXX)

add_subdirectory(${FLIPNET_SOURCE_DIR} flipnet)

# The libraries under the names the package exports, the programs and tests not at all.
foreach(target flipnet::runtime flipnet::can flipnet::control flipnet::port_linux)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "flipnet_parent: no target ${target}")
  endif()
endforeach()
foreach(target flipnet-ecu flipnet-replay flipnet-export test_runtime flipnet_benchmarks)
  if(TARGET ${target})
    message(FATAL_ERROR "flipnet_parent: flipnet-rt made ${target}, which a parent did not ask for")
  endif()
endforeach()
add_executable(parent_firmware ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/consumer.cc)
target_link_libraries(parent_firmware PRIVATE flipnet::port_linux)

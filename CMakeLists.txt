cmake_minimum_required(VERSION 3.18)
project(flipnet-rt VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FLIPNET_BUILD_TOOLS "Build the host tools (exporter, replay)" ON)
option(FLIPNET_BUILD_TESTS "Build the tests" ON)
option(FLIPNET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLIPNET_WERROR "Treat warnings as errors" OFF)

set(FLIPNET_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(FLIPNET_WERROR)
  list(APPEND FLIPNET_WARNINGS -Werror)
endif()
if(FLIPNET_SANITIZE)
  # No vptr check: it needs RTTI for every polymorphic type, and the runtime and the port are
  # built without it (-fno-rtti), so a tool deriving from their interfaces would not link.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(kissfft REQUIRED COMPONENTS SHARED float)

add_subdirectory(runtime)
add_subdirectory(ports)
if(FLIPNET_BUILD_TOOLS)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(libzip REQUIRED)
  add_subdirectory(tools)
endif()
if(FLIPNET_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()

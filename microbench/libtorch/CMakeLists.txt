# The LibTorch side of microbench/compare.py: a TorchScript FlipNet timed call by call from C++.
# Built by compare.py into a build directory of its own; not part of the flipnet-rt build.
# Debian's libtorch-dev installs its CMake package in /usr/lib/x86_64-linux-gnu/cmake/Torch.
cmake_minimum_required(VERSION 3.18)
project(flipnet-libtorch-step LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Torch REQUIRED)

add_executable(libtorch_step libtorch_step.cc)
# flipnet-rt's FLIPNET_WARNINGS (this project stands alone, so they are spelled out).
target_compile_options(libtorch_step PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
target_link_libraries(libtorch_step PRIVATE ${TORCH_LIBRARIES})

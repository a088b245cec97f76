add_library(flipnet_allocation_counter STATIC support/allocation_counter.cc)
target_include_directories(flipnet_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})

# Tests find committed fixtures under tests/ and the real-world ones in ../shared/fixtures.
set(FLIPNET_TEST_DEFINITIONS
  FLIPNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLIPNET_SHARED_FIXTURES="${PROJECT_SOURCE_DIR}/../shared/fixtures")

add_subdirectory(runtime)
foreach(dir checkpoint export golden tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

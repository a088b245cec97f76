add_library(flipnet_allocation_counter STATIC support/allocation_counter.cc)
target_include_directories(flipnet_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flipnet_allocation_counter PUBLIC flipnet_heap_call_counter)

# Tests find committed fixtures under tests/ and the real-world ones in ../shared/fixtures.
set(FLIPNET_TEST_DEFINITIONS
  FLIPNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLIPNET_SHARED_FIXTURES="${PROJECT_SOURCE_DIR}/../shared/fixtures")

add_subdirectory(runtime)
foreach(dir checkpoint export golden tools models sim dbc can hil plant control ecu latency)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The committed .clang-format is the style: a file that drifts from it fails this test.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
if(CLANG_FORMAT)
  add_test(NAME style.clang_format
    COMMAND sh -c "git ls-files '*.cc' '*.h' | xargs ${CLANG_FORMAT} --dry-run -Werror"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# Host tools. The checkpoint readers are built only once their CMakeLists.txt exists.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/export/checkpoint/CMakeLists.txt)
  add_subdirectory(export/checkpoint)
endif()
add_subdirectory(export)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replay/CMakeLists.txt)
  add_subdirectory(replay)
endif()

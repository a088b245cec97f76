# Host tools. A tool folder is built once its CMakeLists.txt exists.
add_subdirectory(common)
foreach(dir export/checkpoint export replay sim dbc ecu plant latency)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# flipnet-rt as another project consumes it (docs/consuming.md): installed and found with
# find_package, or built inside the other project with add_subdirectory.
set(package_generator -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM})

add_test(NAME package.subproject_builds_only_the_libraries_and_keeps_the_parent_build_type
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DPARENT_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/parent -DWORK=${CMAKE_CURRENT_BINARY_DIR}/parent
    ${package_generator} -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_subproject.cmake)
set_tests_properties(package.subproject_builds_only_the_libraries_and_keeps_the_parent_build_type
  PROPERTIES LABELS package TIMEOUT 300)

# The consumer needs the install rules, and flipnet-replay for its reference actions.
if(NOT FLIPNET_INSTALL OR NOT TARGET flipnet-replay)
  return()
endif()
if(NOT CMAKE_READELF)
  find_program(CMAKE_READELF readelf)
endif()
flipnet_target_command(package_replay flipnet-replay)
string(JOIN "|" package_runner ${FLIPNET_ON_TARGET})
# The lane-keeping FlipNet: its 2-D filter runs KISS FFT, and its blob carries a CAN binding.
set(package_model ${PROJECT_SOURCE_DIR}/models/lane-keeping/flipnet)
add_test(NAME package.consumer_runs_a_blob_through_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DCONFIG=$<CONFIG>
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer ${package_generator}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DRUNNER=${package_runner}" "-DREPLAY=${package_replay}"
    -DBLOB=${package_model}.flip -DOBSERVATIONS=${package_model}-observations.csv
    -DREADELF=${CMAKE_READELF} -DSTATIC_FIRMWARE=${FLIPNET_STATIC_FIRMWARE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package.consumer_runs_a_blob_through_find_package PROPERTIES
  LABELS package PROCESSORS 2 TIMEOUT 900)

# Rules about the repository as a whole, read from its files (host build only: the files are the
# same for every target).
set(path_checker ${CMAKE_CURRENT_SOURCE_DIR}/check_paths_stay_inside.py)
add_test(NAME repository.no_file_names_a_path_outside_the_repository
  COMMAND /usr/bin/python3 ${path_checker} ${PROJECT_SOURCE_DIR})
add_test(NAME repository.path_checker_catches_each_kind_of_outside_path
  COMMAND /usr/bin/python3 ${path_checker} --self-test)
# A Catch test case whose name CTest would split (a ';') or merge (a repeated name) never runs.
set(name_checker ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.py)
add_test(NAME repository.every_test_case_name_runs_under_ctest
  COMMAND /usr/bin/python3 ${name_checker} ${PROJECT_SOURCE_DIR}/tests)
add_test(NAME repository.test_name_checker_catches_a_split_and_a_repeated_name
  COMMAND /usr/bin/python3 ${name_checker} --self-test)
set_tests_properties(repository.no_file_names_a_path_outside_the_repository
  repository.path_checker_catches_each_kind_of_outside_path
  repository.every_test_case_name_runs_under_ctest
  repository.test_name_checker_catches_a_split_and_a_repeated_name
  PROPERTIES LABELS repository TIMEOUT 60)

# The committed .clang-format is the style: a .cc or .h file that drifts from it fails the first
# test; the second plants trees in the build folder to show the check can fail.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
set(style_checker ${CMAKE_CURRENT_SOURCE_DIR}/check_style.cmake)
add_test(NAME style.clang_format
  COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
    -P ${style_checker})
add_test(NAME style.check_fails_on_a_misformatted_file_and_on_an_empty_tree
  COMMAND ${CMAKE_COMMAND} -DCHECKER=${style_checker} -DCLANG_FORMAT=${CLANG_FORMAT}
    -DSTYLE=${PROJECT_SOURCE_DIR}/.clang-format -DWORK=${CMAKE_CURRENT_BINARY_DIR}/style_self_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_style_self_test.cmake)
set_tests_properties(style.clang_format style.check_fails_on_a_misformatted_file_and_on_an_empty_tree
  PROPERTIES LABELS style TIMEOUT 120)

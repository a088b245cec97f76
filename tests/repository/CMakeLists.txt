# Rules about the repository as a whole, read from its files (host build only: the files are the
# same for every target).
set(path_checker ${CMAKE_CURRENT_SOURCE_DIR}/check_paths_stay_inside.py)
add_test(NAME repository.no_file_names_a_path_outside_the_repository
  COMMAND /usr/bin/python3 ${path_checker} ${PROJECT_SOURCE_DIR})
add_test(NAME repository.path_checker_catches_each_kind_of_outside_path
  COMMAND /usr/bin/python3 ${path_checker} --self-test)
set_tests_properties(repository.no_file_names_a_path_outside_the_repository
  repository.path_checker_catches_each_kind_of_outside_path PROPERTIES LABELS repository TIMEOUT 60)

# Static analysis as part of the build (the analysis preset, docs/static-analysis.md): with
# FLIPNET_STATIC_ANALYSIS=ON every source of runtime/ and ports/ goes through clang-tidy 14 (the
# checks of .clang-tidy, which also pick the headers it reports) and cppcheck before it is
# compiled, and any finding of either fails that source's compile. Other folders' targets (tools,
# tests, KISS FFT) are not analysed. Included after runtime/ and ports/ are added: every target
# they define is marked, whatever its name.
option(FLIPNET_STATIC_ANALYSIS "Run clang-tidy and cppcheck on runtime/ and ports/ as they compile" OFF)
if(NOT FLIPNET_STATIC_ANALYSIS)
  return()
endif()
find_program(FLIPNET_CLANG_TIDY clang-tidy-14 REQUIRED DOC "clang-tidy for FLIPNET_STATIC_ANALYSIS")
find_program(FLIPNET_CPPCHECK cppcheck REQUIRED DOC "cppcheck for FLIPNET_STATIC_ANALYSIS")
set(flipnet_clang_tidy ${FLIPNET_CLANG_TIDY} --quiet --warnings-as-errors=*)
# cppcheck: warning, style, performance and portability (not information: it reports only that
# system headers were not followed). Findings under /usr (Eigen, KISS FFT, the C library) are
# not reported. Suppressions carry their reason: on the line (inline) or in
# .cppcheck-suppressions (whole message ids).
set(flipnet_cppcheck ${FLIPNET_CPPCHECK} --enable=warning,style,performance,portability --std=c++17
    --library=posix --inline-suppr --suppressions-list=${PROJECT_SOURCE_DIR}/.cppcheck-suppressions
    --error-exitcode=1 --quiet --suppress=*:/usr/*
    "--template={file}:{line}:{column}: {severity}: {message} [{id}]")

set(flipnet_analysis_config ${PROJECT_SOURCE_DIR}/.clang-tidy ${PROJECT_SOURCE_DIR}/ports/.clang-tidy
    ${PROJECT_SOURCE_DIR}/.cppcheck-suppressions)

function(flipnet_analyse_targets_in dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY" AND NOT type STREQUAL "UTILITY")
      set_target_properties(${target} PROPERTIES CXX_CLANG_TIDY "${flipnet_clang_tidy}"
                                                 CXX_CPPCHECK "${flipnet_cppcheck}")
      # A changed check list or suppression analyses every source again, as a changed flag would.
      get_target_property(sources ${target} SOURCES)
      get_target_property(source_dir ${target} SOURCE_DIR)
      list(TRANSFORM sources PREPEND ${source_dir}/ REGEX "^[^/]")
      set_property(SOURCE ${sources} TARGET_DIRECTORY ${target} APPEND PROPERTY OBJECT_DEPENDS
                   ${flipnet_analysis_config})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir ${subdirs})
    flipnet_analyse_targets_in(${subdir})
  endforeach()
endfunction()
flipnet_analyse_targets_in(${PROJECT_SOURCE_DIR}/runtime)
flipnet_analyse_targets_in(${PROJECT_SOURCE_DIR}/ports)

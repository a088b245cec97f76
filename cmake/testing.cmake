# CTest for the tests of this build: enable_testing(), and valgrind as CTest's memory checker, so
# that `ctest --preset memcheck --test-dir build -T memcheck` runs runtime/'s tests under it
# (docs/hardening.md).
#
# include(CTest) also brings CDash's dashboard targets, a BUILD_TESTING option and a default time
# limit for every test; each is set here on purpose:
# - FLIPNET_BUILD_TESTS stays the one switch for the tests: BUILD_TESTING is set, not a cache
#   option, and this file is only included when the tests are on.
# - No Experimental/Nightly/Continuous targets: nothing here submits to a dashboard.
# - A test without a TIMEOUT of its own is stopped after DART_TESTING_TIMEOUT seconds (CTest's
#   default is 1500): the slowest such test, the long-stream golden test run at full length under
#   qemu-arm, takes about 540 s, so one still running at 900 s has hung.
set(BUILD_TESTING ON)
set_property(GLOBAL PROPERTY CTEST_TARGETS_ADDED 1)
set(DART_TESTING_TIMEOUT 900 CACHE STRING "Seconds a test without a TIMEOUT property may run")
# What fails a memcheck run: any invalid read or write, use of uninitialised memory, or a definite
# or indirect leak makes valgrind exit 99, which fails the test. CTest adds --log-file (one log per
# test in Testing/Temporary/MemoryChecker.<n>.log) and, when set, --suppressions.
find_program(MEMORYCHECK_COMMAND valgrind DOC "The memory checker of ctest -T memcheck")
set(MEMORYCHECK_COMMAND_OPTIONS
    "--tool=memcheck --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=99 --num-callers=30 -q")
include(CTest)

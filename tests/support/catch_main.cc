// The Catch2 main of every test program except the HIL ones (tests/hil/hil_main.cc). Catch2's
// session is by far the costliest object of a test build, so it is compiled once, here, and
// linked into each program (flipnet_catch_main).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

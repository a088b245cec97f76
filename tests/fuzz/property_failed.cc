#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_input.h"

namespace flipnet::testing {

void property_failed(const char* what) {
  std::fprintf(stderr, "fuzz property failed: %s\n", what);
  std::abort();
}

}  // namespace flipnet::testing

// The HIL tests' main. Inside scripts/can-bench.sh a CAN stack is there and every case runs;
// started by hand on a host without CAN it exits 77 (CTest's SKIP) and says why, instead of
// failing every case with the same socket error.
#define CATCH_CONFIG_RUNNER
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  const int probe = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (probe < 0) {
    const bool in_bench = std::getenv("CAN_BENCH_MODE") != nullptr;
    std::fprintf(stderr, "%s: no CAN_RAW socket here (%s); run it through scripts/can-bench.sh\n",
                 in_bench ? "FAIL" : "SKIP", std::strerror(errno));
    return in_bench ? 1 : 77;
  }
  close(probe);
  std::printf("HIL tests on a %s kernel CAN stack\n",
              std::getenv("CAN_BENCH_MODE") ? std::getenv("CAN_BENCH_MODE") : "native (by hand)");
  return Catch::Session().run(argc, argv);
}

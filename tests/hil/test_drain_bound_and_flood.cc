// The receive bound and a flood: a drain reads at most as many messages as the caller's span
// holds, and a cangen -g 0 flood into a small socket buffer ends as counted kernel drops
// (SO_RXQ_OVFL), every frame either received or counted, with every call bounded.
#include <poll.h>
#include <time.h>

#include <catch2/catch.hpp>

#include "ports/linux/realtime_to_monotonic.h"
#include "tests/hil/bench_interfaces.h"
#include "tests/hil/peer_process.h"
#include "tests/hil/port_helpers.h"

namespace flipnet::linux_port::testing {

TEST_CASE("a drain reads at most the bound per call and says when it reached it", "[faults]") {
  const char* iface = fd_interface();
  PortOptions options;
  options.rx_ids = {{0x123, false}};
  auto port = open_port(iface, options);
  auto witness = open_port(iface, options);  // sees the same frames: tells when all 10 are in
  REQUIRE(run_peer({"cangen", iface, "-I", "123", "-L", "8", "-D", "i", "-n", "10", "-g", "0"},
                   30000) == 0);
  REQUIRE(receive_frames(*witness, 10, 10000).size() == 10);
  pollfd p{port->native_handle(), POLLIN, 0};
  REQUIRE(poll(&p, 1, 1000) == 1);
  ReceivedCanFrame out[4];
  auto first = port->receive({out, 4});
  CHECK(first.frames == 4);
  CHECK(first.bound_reached);
  auto second = port->receive({out, 4});
  CHECK(second.frames == 4);
  CHECK(second.bound_reached);
  auto third = port->receive({out, 4});
  CHECK(third.frames == 2);
  CHECK_FALSE(third.bound_reached);
  CHECK(port->receive({out, 4}).frames == 0);
  CHECK(port->counters().rx_frames == 10);
}

TEST_CASE("a cangen -g 0 flood is counted as kernel drops, with no crash and no stall",
          "[faults]") {
  const char* iface = fd_interface();
  constexpr int kFlood = 20000;
  constexpr size_t kBound = 32;
  PortOptions options;
  options.rx_ids = {{0x123, false}};
  options.receive_buffer_bytes = 4096;  // the kernel doubles it: a few dozen frames
  auto port = open_port(iface, options);
  PeerProcess cangen;
  REQUIRE(cangen.start(
      {"cangen", iface, "-I", "123", "-L", "8", "-g", "0", "-n", std::to_string(kFlood)}));
  // A 1 kHz loop's drain while the flood runs, then until the queue is empty.
  uint64_t received = 0;
  int64_t slowest_call_ns = 0;
  ReceivedCanFrame out[kBound];
  const timespec one_ms{0, 1000000};
  bool flooding = true;
  for (int cycle = 0; cycle < 120000; ++cycle) {
    const int64_t start = linux_port::clock_ns(CLOCK_MONOTONIC);
    const auto result = port->receive({out, kBound});
    const int64_t took = linux_port::clock_ns(CLOCK_MONOTONIC) - start;
    slowest_call_ns = took > slowest_call_ns ? took : slowest_call_ns;
    REQUIRE(result.frames <= kBound);
    REQUIRE(result.status == linux_port::CanIoStatus::kOk);
    received += result.frames;
    if (flooding) flooding = !cangen.has_exited();
    if (!flooding && result.frames == 0) break;
    nanosleep(&one_ms, nullptr);
  }
  INFO("cangen: " << cangen.output());
  CHECK_FALSE(flooding);
  // SO_RXQ_OVFL rides on frames queued after a drop: one more frame carries the final total.
  REQUIRE(run_peer({"cansend", iface, "123#FF"}, 10000) == 0);
  const auto last = receive_frames(*port, 1, 10000);
  REQUIRE(last.size() == 1);
  const uint32_t drops = port->counters().rx_kernel_drops;
  WARN("flood of " << kFlood << ": received " << received << ", kernel drops " << drops
                   << ", slowest drain call " << slowest_call_ns / 1000 << " us");
  CHECK(drops > 0);
  CHECK(received + drops == kFlood);
  CHECK(port->counters().rx_frames == received + 1);
}

}  // namespace flipnet::linux_port::testing

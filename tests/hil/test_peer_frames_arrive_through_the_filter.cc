// Frames from cansend and python-can, through the port's kernel filter: only the bound ids come
// in (standard and extended 0x123 differ, remote requests stay out), with FD, BRS and a kernel
// stamp that lies on CLOCK_MONOTONIC between the send and the receive.
#include <time.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>
#include <vector>

#include "ports/linux/realtime_to_monotonic.h"
#include "tests/hil/bench_interfaces.h"
#include "tests/hil/peer_process.h"
#include "tests/hil/port_helpers.h"

namespace flipnet::linux_port::testing {

TEST_CASE("only the bound ids arrive from cansend: id width, remote frames and FD kept apart",
          "[frames]") {
  const char* iface = fd_interface();
  PortOptions options;
  options.rx_ids = {{0x123, false}, {0x18DAF110, true}, {0x7FF, false}};
  auto port = open_port(iface, options);
  const std::string fd_payload = hex_bytes(counting_bytes(64, 0).data(), 64);
  // The bound 0x7FF goes last: frames of one sender arrive in order, so once it is in, any
  // frame the filter let through would be in too.
  const std::vector<std::string> sent = {"123#01",      "124#02",      "00000123#03",
                                         "110#05",      "123#R",       "18DAF111#06",
                                         "18DAF110#04", "000007FF#07", "7FF##1" + fd_payload};
  for (const std::string& text : sent) {
    INFO("cansend " << text);
    REQUIRE(run_peer({"cansend", iface, text}, 10000) == 0);
  }
  const auto frames = receive_frames(*port, 3, 10000);
  REQUIRE(frames.size() == 3);
  CHECK(frames[0].frame.id == 0x123);
  CHECK(frames[0].frame.extended == 0);
  CHECK(hex_bytes(frames[0].frame.data, frames[0].frame.length) == "01");
  CHECK(frames[1].frame.id == 0x18DAF110);
  CHECK(frames[1].frame.extended == 1);
  CHECK(hex_bytes(frames[1].frame.data, frames[1].frame.length) == "04");
  CHECK(frames[2].frame.id == 0x7FF);
  CHECK(frames[2].frame.fd == 1);
  CHECK(frames[2].fd_flags == CANFD_BRS);
  CHECK(hex_bytes(frames[2].frame.data, frames[2].frame.length) == fd_payload);
  ReceivedCanFrame more[8];
  CHECK(port->receive({more, 8}).frames == 0);
  CHECK(port->counters().rx_frames == 3);
  CHECK(port->counters().rx_ignored == 0);  // the kernel filtered the remote frame, not the port
}

TEST_CASE("frames from python-can arrive with FD and BRS flags and a CLOCK_MONOTONIC stamp",
          "[frames]") {
  const char* iface = fd_interface();
  PortOptions options;
  options.rx_ids = {{0x123, false}, {0x1ABCDE0F, true}};
  auto port = open_port(iface, options);
  const std::string payload = hex_bytes(counting_bytes(48, 0x30).data(), 48);
  const int64_t before = linux_port::clock_ns(CLOCK_MONOTONIC);
  REQUIRE(run_peer({"/usr/bin/python3", FLIPNET_SOURCE_DIR "/tests/hil/python_can_peer.py", "send",
                    iface, "123##1" + payload, "1ABCDE0F#0102", "124#03"},
                   60000) == 0);
  const auto frames = receive_frames(*port, 2, 10000);
  const int64_t after = linux_port::clock_ns(CLOCK_MONOTONIC);
  REQUIRE(frames.size() == 2);
  CHECK(frames[0].frame.id == 0x123);
  CHECK(frames[0].frame.fd == 1);
  CHECK(frames[0].fd_flags == CANFD_BRS);
  CHECK(hex_bytes(frames[0].frame.data, frames[0].frame.length) == payload);
  CHECK(frames[1].frame.id == 0x1ABCDE0F);
  CHECK(frames[1].frame.extended == 1);
  CHECK(frames[1].frame.fd == 0);
  CHECK(hex_bytes(frames[1].frame.data, frames[1].frame.length) == "0102");
  const int64_t offset = linux_port::realtime_minus_monotonic_ns();
  for (const ReceivedCanFrame& f : frames) {
    CHECK(f.monotonic_ns >= before);
    CHECK(f.monotonic_ns <= after);
    // The stamp is the kernel's realtime one, moved by the clocks' offset. Both offsets are
    // measured: in UML a clock read is a ~100 us system call and the host may deschedule the
    // guest between reads, hence 10 ms of slack; a wall-clock step would show as more.
    CHECK(std::llabs(f.realtime_ns - f.monotonic_ns - offset) < 10000000);
  }
  CHECK(port->counters().rx_missing_timestamps == 0);
  CHECK(receive_frames(*port, 1, 200).empty());  // the unbound 0x124, sent last, stayed out
}

}  // namespace flipnet::linux_port::testing

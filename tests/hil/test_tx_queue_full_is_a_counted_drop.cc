// A full transmit path is a counted drop, never an error that stops the loop: a qdisc that holds
// frames makes the kernel answer ENOBUFS once its limit is reached (as a device queue without
// ACKs would), and EAGAIN once the frames it holds fill the socket's send buffer. vcan alone never
// does either.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "tests/hil/bench_interfaces.h"
#include "tests/hil/peer_process.h"
#include "tests/hil/port_helpers.h"

namespace flipnet::linux_port::testing {
namespace {

using linux_port::CanIoStatus;

// A root qdisc on the interface for the test's lifetime, removed (frames and all) at the end.
class HeldQdisc {
 public:
  HeldQdisc(const char* iface, const std::vector<std::string>& qdisc) : iface_(iface) {
    std::vector<std::string> command = {"tc", "qdisc", "add", "dev", iface, "root"};
    command.insert(command.end(), qdisc.begin(), qdisc.end());
    std::string output;
    ok_ = run_peer(command, 10000, &output) == 0;
    if (!ok_) WARN("tc qdisc add failed: " << output);
  }
  ~HeldQdisc() { run_peer({"tc", "qdisc", "del", "dev", iface_, "root"}, 10000); }
  bool ok() const { return ok_; }

 private:
  const char* iface_;
  bool ok_ = false;
};

}  // namespace

TEST_CASE("a full device queue (ENOBUFS) is a counted drop and sending goes on after it",
          "[faults]") {
  const char* iface = fd_interface();
  auto port = open_port(iface, {});
  const can::CanFrame frame = make_frame(0x321, false, false, {1, 2, 3});
  {
    // netem holds every frame 10 s and takes 4; it orphans what it holds (no socket memory).
    HeldQdisc qdisc(iface, {"netem", "delay", "10s", "limit", "4"});
    REQUIRE(qdisc.ok());
    int sent = 0, dropped = 0;
    for (int i = 0; i < 10; ++i) {
      const CanIoStatus status = port->send(frame);
      REQUIRE((status == CanIoStatus::kOk || status == CanIoStatus::kDropped));
      (status == CanIoStatus::kOk ? sent : dropped) += 1;
    }
    CHECK(sent == 4);
    CHECK(dropped == 6);
    CHECK(port->counters().tx_dropped_no_buffer == 6);
    CHECK(port->counters().tx_drops_in_a_row == 6);
  }
  CHECK(port->send(frame) == CanIoStatus::kOk);
  CHECK(port->counters().tx_drops_in_a_row == 0);
  CHECK(port->counters().unexpected_errors == 0);
}

TEST_CASE("a full socket send buffer (EAGAIN) is a counted drop and sending goes on after it",
          "[faults]") {
  const char* iface = fd_interface();
  PortOptions options;
  options.send_buffer_bytes = 1;  // the kernel's minimum: a handful of frames in flight
  auto port = open_port(iface, options);
  const can::CanFrame frame = make_frame(0x321, false, true, counting_bytes(64, 0));
  {
    // tbf at 8 bit/s lets one burst through and holds the rest, still charged to the socket.
    HeldQdisc qdisc(iface, {"tbf", "rate", "8bit", "burst", "200", "limit", "1000000"});
    REQUIRE(qdisc.ok());
    int sent = 0;
    CanIoStatus status = CanIoStatus::kOk;
    while (sent < 10000 && (status = port->send(frame)) == CanIoStatus::kOk) ++sent;
    WARN("frames in flight before EAGAIN: " << sent);
    CHECK(status == CanIoStatus::kDropped);
    CHECK(port->send(frame) == CanIoStatus::kDropped);
    CHECK(port->counters().tx_dropped_would_block == 2);
    CHECK(port->counters().tx_dropped_no_buffer == 0);
  }
  // Deleting the qdisc frees the held frames, and the send buffer with them.
  CHECK(port->send(frame) == CanIoStatus::kOk);
  CHECK(port->counters().unexpected_errors == 0);
}

}  // namespace flipnet::linux_port::testing

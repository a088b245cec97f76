// Frames the port sends, as independent receivers on the same kernel see them: candump -L and
// python-can must report the same id, id width, FD and BRS flags and bytes the port was given.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "tests/hil/bench_interfaces.h"
#include "tests/hil/candump_line.h"
#include "tests/hil/peer_process.h"
#include "tests/hil/port_helpers.h"

namespace flipnet::linux_port::testing {
namespace {

struct Sent {
  can::CanFrame frame;
  bool bitrate_switch;
};

std::vector<Sent> frames_to_send() {
  return {
      {make_frame(0x123, false, false, {0xDE, 0xAD, 0xBE, 0xEF}), false},
      {make_frame(0x1ABCDE0F, true, false, counting_bytes(8, 0x10)), false},
      {make_frame(0x000, false, false, {}), false},
      {make_frame(0x7FF, false, true, counting_bytes(64, 0x40)), true},
      {make_frame(0x18DAF110, true, true, counting_bytes(12, 0xA0)), true},
      {make_frame(0x124, false, true, counting_bytes(20, 0x01)), false},  // FD without BRS
  };
}

void send_all(CanSocket& with_brs, CanSocket& without_brs) {
  for (const Sent& s : frames_to_send()) {
    CanSocket& port = s.frame.fd && !s.bitrate_switch ? without_brs : with_brs;
    REQUIRE(port.send(s.frame) == linux_port::CanIoStatus::kOk);
  }
}

void check_logged(const std::vector<LoggedFrame>& logged) {
  const std::vector<Sent> sent = frames_to_send();
  REQUIRE(logged.size() == sent.size());
  for (size_t i = 0; i < sent.size(); ++i) {
    const can::CanFrame& f = sent[i].frame;
    INFO("frame #" << i << ": " << cansend_text(f, sent[i].bitrate_switch));
    CHECK(logged[i].id == f.id);
    CHECK(logged[i].extended == (f.extended == 1));
    CHECK(logged[i].fd == (f.fd == 1));
    CHECK((logged[i].fd_flags & 0x3) == (sent[i].bitrate_switch ? 1 : 0));
    CHECK(hex_bytes(logged[i].data.data(), logged[i].data.size()) == hex_bytes(f.data, f.length));
    CHECK_FALSE(logged[i].remote);
    CHECK_FALSE(logged[i].error);
  }
}

std::vector<LoggedFrame> without_ids(std::vector<LoggedFrame> frames, uint32_t a, uint32_t b) {
  std::vector<LoggedFrame> kept;
  for (const LoggedFrame& f : frames) {
    if (f.extended || (f.id != a && f.id != b)) kept.push_back(f);
  }
  return kept;
}

}  // namespace

TEST_CASE("frames the port sends reach candump with their id, format, BRS flag and bytes",
          "[frames]") {
  const char* iface = fd_interface();
  PortOptions brs_off;
  brs_off.bitrate_switch = false;
  auto port = open_port(iface, {});
  auto port_without_brs = open_port(iface, brs_off);
  PeerProcess candump;
  REQUIRE(candump.start({"candump", "-L", iface}));
  // candump listens some time after it starts: probe with 0x7AB until it shows one.
  bool listening = false;
  for (int i = 0; i < 300 && !listening; ++i) {
    port->send(make_frame(0x7AB, false, false, {0x55}));
    listening = candump.wait_for_output("7AB#", 100);
  }
  INFO("candump output: " << candump.output());
  REQUIRE(listening);
  send_all(*port, *port_without_brs);
  REQUIRE(port->send(make_frame(0x7AC, false, false, {0xEE})) == linux_port::CanIoStatus::kOk);
  REQUIRE(candump.wait_for_output("7AC#", 10000));
  candump.stop();
  check_logged(without_ids(parse_candump_output(candump.output()), 0x7AB, 0x7AC));
  CHECK(port->counters().tx_frames >= 6);
}

TEST_CASE("frames the port sends reach python-can with their id, format, BRS flag and bytes",
          "[frames]") {
  const char* iface = fd_interface();
  PortOptions brs_off;
  brs_off.bitrate_switch = false;
  auto port = open_port(iface, {});
  auto port_without_brs = open_port(iface, brs_off);
  PeerProcess python;
  const std::string count = std::to_string(frames_to_send().size());
  REQUIRE(python.start({"/usr/bin/python3", FLIPNET_SOURCE_DIR "/tests/hil/python_can_peer.py",
                        "recv", iface, count, "60"}));
  INFO("python-can output: " << python.output());
  REQUIRE(python.wait_for_output("ready", 60000));  // importing python-can is slow in UML
  send_all(*port, *port_without_brs);
  REQUIRE(python.wait_for_exit(30000) == 0);
  check_logged(parse_candump_output(python.output()));
}

}  // namespace flipnet::linux_port::testing

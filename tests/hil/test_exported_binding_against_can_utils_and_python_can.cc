// A blob exported by the real flipnet-export (make_test_checkpoint's 3-in, 2-out MLP bound to
// tests/hil/fixtures/hil_binding.dbc, E2E P05 DataID 0x1234 max delta 2 on BrakeStatus; see
// CMakeLists.txt) loaded with LoadedPolicy + prepare_io_binding, and driven over the kernel CAN
// stack by peers the project did not write: cansend, candump -L and python-can
// (can_binding_peer.py, which packs, protects and computes its expected values on its own).
//
// Binding order (flipnet-export --inspect): message 0 BrakeStatus 0x100 classic rx (obs[0]
// BrakePressure 24|16@1- (0.5,-10)), 1 ChassisFd 0x18FEF1E5 extended FD 16 rx (obs[1] YawRate
// 7|16@0- (0.01,0), obs[2] Speed 84|12@1+ (0.05,2)), 2 MotorCmd 0x200 classic tx (act[0]
// TorqueCmd 11|12@0- (0.25,0)), 3 ActuatorFd 0x1ABCDE01 extended FD 12 tx (act[1] SteerCmd
// 72|16@1- (0.1,5)).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/action_frames.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/observation_slots.h"
#include "tests/hil/bench_interfaces.h"
#include "tests/hil/candump_line.h"
#include "tests/hil/peer_process.h"
#include "tests/hil/port_helpers.h"

namespace flipnet::linux_port::testing {
namespace {

using can::E2eP05Status;
using can::FrameVerdict;

// The exported blob, its binding, and the runtime's receive and send sides over it.
struct Bound {
  linux_port::LoadedPolicy loaded;
  can::IoBinding io;
  can::ObservationSlots slots;
  can::ActionFrames sender;

  void load() {
    char error[256] = {};
    INFO("blob " FLIPNET_HIL_BINDING_BLOB);
    REQUIRE(loaded.load(FLIPNET_HIL_BINDING_BLOB, true, error, sizeof error));
    REQUIRE(can::prepare_io_binding(loaded.view(), loaded.model(), &io).ok());
    REQUIRE(io.message_count == 4);
    REQUIRE(slots.init(io).ok());
    REQUIRE(sender.init(io).ok());
  }
  // The kernel filters: exactly the binding's receive messages.
  std::vector<CanRxId> rx_ids() const {
    std::vector<CanRxId> ids;
    for (uint32_t m = 0; m < io.message_count; ++m) {
      if (io.is_receive(m)) ids.push_back({io.messages[m].id, io.messages[m].extended == 1});
    }
    return ids;
  }
  std::unique_ptr<CanSocket> open() const {
    PortOptions options;
    options.rx_ids = rx_ids();
    options.needs_fd = true;
    return open_port(fd_interface(), options);
  }
};

bool close_to(float actual, double expected) {
  return std::fabs(static_cast<double>(actual) - expected) <=
         1e-6 * std::fmax(1.0, std::fabs(expected));
}

const char* status_name(E2eP05Status s) {
  switch (s) {
    case E2eP05Status::kOk:
      return "OK";
    case E2eP05Status::kNoNewData:
      return "NONEWDATA";
    case E2eP05Status::kError:
      return "ERROR";
    case E2eP05Status::kRepeated:
      return "REPEATED";
    case E2eP05Status::kOkSomeLost:
      return "OKSOMELOST";
    case E2eP05Status::kWrongSequence:
      return "WRONGSEQUENCE";
  }
  return "?";
}

// The action frames of two encode rounds, and their bytes worked out by hand from the DBC:
// TorqueCmd -37.25 Nm -> raw -149 = 0xF6B, Motorola MSB at bit 11: byte 1 low nibble, byte 2;
// SteerCmd -12.3 deg -> (-12.3 - 5) / 0.1 = -173 = 0xFF53, Intel at byte 9. Round 2: TorqueCmd
// 600 clamps to 511.75 = raw 0x7FF; SteerCmd 5 deg is raw 0.
struct Expected {
  uint32_t id;
  bool extended, fd;
  const char* hex;
};
const float kActions[2][2] = {{-37.25f, -12.3f}, {600.0f, 5.0f}};
const Expected kActionFrames[4] = {
    {0x200, false, false, "000F6B0000000000"},
    {0x1ABCDE01, true, true, "00000000000000000053FF00"},
    {0x200, false, false, "0007FF0000000000"},
    {0x1ABCDE01, true, true, "000000000000000000000000"},
};

// Encodes both rounds and sends the four frames through `port`.
void send_action_frames(Bound& b, CanSocket& port) {
  REQUIRE(b.sender.frame_count() == 2);
  for (int round = 0; round < 2; ++round) {
    can::CanFrame frames[2];
    can::EncodeReport report;
    uint8_t clamped[2] = {};
    REQUIRE(b.sender.encode_actions({kActions[round], 2}, {frames, 2}, &report, {clamped, 2}).ok());
    REQUIRE(report.frame_count == 2);
    CHECK(report.clamped_count == (round == 0 ? 0u : 1u));
    CHECK(clamped[0] == (round == 0 ? 0 : 1));
    CHECK(clamped[1] == 0);
    for (const can::CanFrame& f : frames) REQUIRE(port.send(f) == linux_port::CanIoStatus::kOk);
  }
}

void check_action_frames(const std::vector<LoggedFrame>& logged) {
  REQUIRE(logged.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    INFO("action frame #" << i);
    CHECK(logged[i].id == kActionFrames[i].id);
    CHECK(logged[i].extended == kActionFrames[i].extended);
    CHECK(logged[i].fd == kActionFrames[i].fd);
    if (kActionFrames[i].fd) CHECK((logged[i].fd_flags & 0x1) == 1);  // BRS, the port's default
    CHECK(hex_bytes(logged[i].data.data(), logged[i].data.size()) == kActionFrames[i].hex);
  }
}

// One "frame ID EXT STATUS UPDATED SLOT=VALUE..." line of can_binding_peer.py.
struct PeerFrame {
  uint32_t id = 0;
  bool extended = false;
  std::string status;
  bool updated = false;
  std::vector<std::pair<uint32_t, double>> values;
};

std::vector<PeerFrame> peer_frames(const std::string& output) {
  std::vector<PeerFrame> frames;
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string word, id, item;
    int extended = 0, updated = 0;
    words >> word;
    if (word != "frame") continue;
    PeerFrame f;
    words >> id >> extended >> f.status >> updated;
    f.id = static_cast<uint32_t>(std::stoul(id, nullptr, 16));
    f.extended = extended == 1;
    f.updated = updated == 1;
    while (words >> item) {
      const size_t eq = item.find('=');
      f.values.push_back(
          {static_cast<uint32_t>(std::stoul(item.substr(0, eq))), std::stod(item.substr(eq + 1))});
    }
    frames.push_back(f);
  }
  return frames;
}

}  // namespace

TEST_CASE(
    "cansend frames pass the binding's kernel filters and decode to the DBC's values, "
    "unbound ids never arrive",
    "[binding]") {
  Bound b;
  b.load();
  auto port = b.open();
  const char* iface = fd_interface();
  // Not bound: a neighbouring id, the extended twin of 0x100, a neighbouring extended id, and
  // a remote frame of the bound 0x100. Then the two bound messages, last.
  const std::vector<std::string> unbound = {"101#2108001122334455", "00000100#2108001122334455",
                                            "18FEF1E6##180000000000000000000F0FF00000000", "100#R"};
  for (const std::string& text : unbound) {
    INFO("cansend " << text);
    REQUIRE(run_peer({"cansend", iface, text}, 10000) == 0);
  }
  // BrakeStatus: the E2E reference vector (DataID 0x1234, counter 0), BrakePressure raw 0x2211 =
  // 8721 -> 8721 * 0.5 - 10 = 4350.5. ChassisFd: YawRate raw 0x8000 -> -327.68, Speed raw 0xFFF
  // at bit 84 -> 4095 * 0.05 + 2 = 206.75.
  REQUIRE(run_peer({"cansend", iface, "100#2108001122334455"}, 10000) == 0);
  REQUIRE(run_peer({"cansend", iface, "18FEF1E5##180000000000000000000F0FF00000000"}, 10000) == 0);
  std::vector<ReceivedCanFrame> got = receive_frames(*port, 2, 10000);
  const std::vector<ReceivedCanFrame> more = receive_frames(*port, 1, 300);  // nothing else
  got.insert(got.end(), more.begin(), more.end());
  REQUIRE(got.size() == 2);
  CHECK(port->counters().rx_frames == 2);
  CHECK(port->counters().rx_ignored == 0);
  CHECK(got[0].frame.id == 0x100);
  CHECK(got[1].frame.id == 0x18FEF1E5);
  CHECK(got[1].frame.extended == 1);
  CHECK(got[1].frame.fd == 1);
  for (const ReceivedCanFrame& r : got) {
    CHECK(b.slots.accept(r.frame, r.monotonic_ns) == FrameVerdict::kUpdated);
  }
  CHECK(b.slots.e2e_status(0) == E2eP05Status::kOk);
  const auto v = b.slots.values();
  CHECK(close_to(v[0], 4350.5));
  CHECK(close_to(v[1], -327.68));
  CHECK(close_to(v[2], 206.75));
  CHECK(b.slots.all_fresh(got[1].monotonic_ns));
  // And had one arrived, the decoder would not take it either.
  CHECK(b.slots.accept(
            make_frame(0x100, true, false, {0x21, 0x08, 0x00, 0x11, 0x22, 0x33, 0x44, 0x55}),
            got[1].monotonic_ns) == FrameVerdict::kNotBound);
  float action[2];
  CHECK(b.loaded.policy().step(b.slots.values(), {action, 2}).ok());
}

TEST_CASE(
    "python-can frames with the script's own E2E decode or are rejected by their status, "
    "the action frames reach python-can with the expected bytes",
    "[binding]") {
  Bound b;
  b.load();
  auto port = b.open();
  PeerProcess python;
  REQUIRE(python.start({"/usr/bin/python3", FLIPNET_SOURCE_DIR "/tests/hil/can_binding_peer.py",
                        fd_interface(), "4", "60"}));
  INFO("python-can output: " << python.output());
  REQUIRE(python.wait_for_output("sent", 60000));  // importing python-can is slow in UML
  const std::vector<PeerFrame> plan = peer_frames(python.output());
  REQUIRE(plan.size() == 9);
  const std::vector<ReceivedCanFrame> got = receive_frames(*port, plan.size(), 10000);
  REQUIRE(got.size() == plan.size());
  std::vector<float> before(b.slots.values().data, b.slots.values().data + 3);
  for (size_t i = 0; i < plan.size(); ++i) {
    const PeerFrame& p = plan[i];
    INFO("frame #" << i << " id " << std::hex << p.id << std::dec << " expected " << p.status);
    REQUIRE(got[i].frame.id == p.id);
    REQUIRE((got[i].frame.extended == 1) == p.extended);
    const FrameVerdict verdict = b.slots.accept(got[i].frame, got[i].monotonic_ns);
    CHECK(verdict == (p.updated ? FrameVerdict::kUpdated : FrameVerdict::kE2eRejected));
    const uint32_t message = b.io.find_message(p.id, p.extended);
    REQUIRE(message != can::kNoMessage);
    if (p.status != "-") CHECK(std::string(status_name(b.slots.e2e_status(message))) == p.status);
    const auto v = b.slots.values();
    std::vector<float> expected = before;
    if (p.updated) {
      for (const auto& sv : p.values) expected[sv.first] = static_cast<float>(sv.second);
    }
    for (uint32_t s = 0; s < 3; ++s) {
      INFO("slot " << s << " = " << v[s] << ", expected " << expected[s]);
      CHECK(close_to(v[s], expected[s]));
    }
    before.assign(v.data, v.data + 3);
  }
  CHECK(b.slots.e2e_rejections(0) == 4);  // REPEATED, ERROR, WRONGSEQUENCE, wrong DataID
  float action[2];
  CHECK(b.loaded.policy().step(b.slots.values(), {action, 2}).ok());

  send_action_frames(b, *port);
  REQUIRE(python.wait_for_exit(30000) == 0);
  check_action_frames(parse_candump_output(python.output()));
}

TEST_CASE("the action frames reach candump -L with the expected bytes", "[binding]") {
  Bound b;
  b.load();
  auto port = b.open();
  auto probe = open_port(fd_interface(), {});  // send-only: candump's start-up probe
  PeerProcess candump;
  REQUIRE(candump.start({"candump", "-L", fd_interface()}));
  bool listening = false;
  for (int i = 0; i < 300 && !listening; ++i) {
    probe->send(make_frame(0x7AB, false, false, {0x55}));
    listening = candump.wait_for_output("7AB#", 100);
  }
  INFO("candump output: " << candump.output());
  REQUIRE(listening);
  send_action_frames(b, *port);
  REQUIRE(probe->send(make_frame(0x7AC, false, false, {0xEE})) == linux_port::CanIoStatus::kOk);
  REQUIRE(candump.wait_for_output("7AC#", 10000));
  candump.stop();
  std::vector<LoggedFrame> logged;
  for (const LoggedFrame& f : parse_candump_output(candump.output())) {
    if (f.extended || (f.id != 0x7AB && f.id != 0x7AC)) logged.push_back(f);
  }
  check_action_frames(logged);
  CHECK(port->counters().tx_frames == 4);
}

}  // namespace flipnet::linux_port::testing

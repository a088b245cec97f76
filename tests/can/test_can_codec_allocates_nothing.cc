// decode, encode, protect and check touch no heap: counted by the interposed allocator
// (tests/support/allocation_counter.cc) over many calls of each.
#include <catch2/catch.hpp>

#include <utility>

#include "runtime/can/can_frame.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/signal_codec.h"
#include "tests/can/make_signal.h"
#include "tests/support/allocation_counter.h"

using namespace flipnet::can;
using flipnet::testing::kIntel;
using flipnet::testing::kMotorola;
using flipnet::testing::make_signal;

TEST_CASE("the CAN codec and E2E P05 allocate nothing", "[allocation]") {
  const SignalLayout signals[] = {
      make_signal(0, 12, kMotorola, true, 0.01, 250, 229.52, 270.47),
      make_signal(24, 7, kIntel, false, 0.5, -10),
      make_signal(39, 32, kMotorola, true, 1, 0, 0, 0, ValueType::kFloat32),
      make_signal(64, 64, kIntel, true, 1, 0, 0, 0, ValueType::kFloat64),
  };
  E2eP05Config config{};
  config.data_id = 0x1234;
  config.data_length_bits = 64 * 8;
  config.offset_bits = 8 * 20;
  config.max_delta_counter = 2;
  CanFrame frame{};
  frame.id = 0x123;
  frame.fd = 1;
  frame.length = 64;
  E2eP05ProtectState sender;
  E2eP05CheckState receiver;
  double sum = 0;
  uint32_t failures = 0, ok_checks = 0;

  flipnet::testing::AllocationCounter counter;
  for (int i = 0; i < 20000; ++i) {
    bool clamped = false;
    for (const SignalLayout& s : signals) {
      failures += encode_signal(s, 240.0 + i * 0.01, frame, &clamped).ok() ? 0 : 1;
    }
    failures += e2e_p05_protect(config, &sender, payload_of(frame)).ok() ? 0 : 1;
    failures +=
        e2e_p05_check(config, &receiver, payload_of(std::as_const(frame)), true).ok() ? 0 : 1;
    ok_checks += receiver.status == E2eP05Status::kOk ? 1 : 0;
    for (const SignalLayout& s : signals) {
      double value = 0;
      failures += decode_signal(s, frame, &value).ok() ? 0 : 1;
      sum += value;
    }
  }
  const size_t allocations = counter.stop();
  CHECK(allocations == 0);
  CHECK(failures == 0);
  CHECK(ok_checks == 20000);
  CHECK(sum != 0);
}

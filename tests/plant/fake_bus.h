// FrameTransport between the plant and a FakeEcu, on a simulated clock: a frame takes
// `latency_ns` to reach the ECU, the answer is queued at once, and a wait for a frame that is not
// there jumps the clock to the ECU's next timeout cycle (or to the deadline). No thread, no sleep.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "tests/plant/fake_ecu.h"
#include "tools/plant/frame_transport.h"

namespace flipnet::tools::plant::testing {

class FakeBus : public FrameTransport {
 public:
  explicit FakeBus(FakeEcu& ecu, int64_t latency_ns = 100000)
      : ecu_(ecu), latency_ns_(latency_ns) {}

  void send(const can::CanFrame& frame) override;
  std::optional<can::CanFrame> receive(int64_t deadline_ns) override;
  int64_t now_ns() override { return now_ns_; }

  uint64_t frames_sent() const { return sent_; }

 private:
  FakeEcu& ecu_;
  int64_t latency_ns_;
  int64_t now_ns_ = 1000000000;  // 1 s: no receive time is ever 0
  std::deque<can::CanFrame> queue_;
  uint64_t sent_ = 0;
};

}  // namespace flipnet::tools::plant::testing

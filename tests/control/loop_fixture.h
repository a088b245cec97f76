// The control loop's test fixture: a blob exported at build time from the shipped lane-keeping
// checkpoint with fixtures/loop_test.dbc (LK_Lateral E2E with max delta 3), a fake bus (frames
// queued by the test, frames sent recorded, health set by the test) and an injected clock. Cycles
// run when the test says, at the times it says: no sleeps, no threads.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "ports/linux/loaded_policy.h"
#include "runtime/can/io_binding.h"
#include "runtime/control/control_loop.h"
#include "tools/common/aligned_bytes.h"

namespace flipnet::control::testing {

constexpr int64_t kMs = 1000000;

class FakeBus final : public CanTransport {
 public:
  size_t receive(Span<ReceivedFrame> out, bool* more) override;
  bool send(const can::CanFrame& frame) override;
  TransportHealth health() const override { return health_; }

  std::deque<ReceivedFrame> inbox;
  int error_batches = 0;  // receive calls still to answer "a full batch, all error frames"
  std::vector<can::CanFrame> sent;
  TransportHealth health_;
  bool drop_sends = false;
};

// Returns `time`, then moves it on by `step` per read: a step of X makes every measured
// duration inside a cycle (compute, cycle) X long.
class FakeClock final : public Clock {
 public:
  int64_t now_ns() override {
    const int64_t t = time;
    time += step;
    return t;
  }
  int64_t time = 0;
  int64_t step = 0;
};

enum class FixtureModel { kFlipNet, kMlp };

struct LoopFixture {
  explicit LoopFixture(FixtureModel kind = FixtureModel::kFlipNet);
  // The loop with `config` (the binding resolved from this fixture's blob); the status of init.
  Status start(const LoopConfig& config);
  Status start() { return start(default_config()); }
  LoopConfig default_config() const;

  // Queues the sensor frames for one observation, both stamped at `at_ns` (E2E counter +1).
  void queue_sensors(double lateral, double heading, int64_t at_ns);
  void queue_lateral(double lateral, int64_t at_ns, bool corrupt_crc = false);
  void queue_heading(float heading, int64_t at_ns);
  // drain + run_cycle at `at_ns` (woke on time); the frames this cycle sent.
  std::vector<can::CanFrame> cycle(int64_t at_ns);
  // The SteerRequest of a sent action frame; asserts the frame is LK_SteerCmd.
  double steer_of(const can::CanFrame& frame) const;
  // The one action frame among `frames` (fails the test if there is not exactly one).
  double steer_in(const std::vector<can::CanFrame>& frames) const;

  flipnet::linux_port::LoadedPolicy opened;
  tools::AlignedBytes blob;  // 16-byte aligned, as BlobView::open needs on every target
  can::IoBinding binding;
  FakeBus bus;
  FakeClock clock;
  LoopEventRing events;
  std::unique_ptr<ControlLoop> loop;
  uint32_t lateral_message = 0, heading_message = 0, steer_message = 0;
  uint8_t lateral_counter = 0;
};

// A second policy over the same model fed the same observations: what the loop's policy must
// output, step for step.
struct ReferencePolicy {
  explicit ReferencePolicy(const LoopFixture& fixture);
  float step(float lateral, float heading);
  flipnet::linux_port::LoadedPolicy opened;
  tools::AlignedBytes blob;  // 16-byte aligned, as BlobView::open needs on every target
};

// The value as the signal carries it: round(value / factor) * factor.
double quantized(double value, double factor);

}  // namespace flipnet::control::testing

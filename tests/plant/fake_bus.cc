#include "tests/plant/fake_bus.h"

#include <algorithm>

namespace flipnet::tools::plant::testing {

void FakeBus::send(const can::CanFrame& frame) {
  ++sent_;
  now_ns_ += latency_ns_;
  std::vector<can::CanFrame> answer;
  ecu_.receive(frame, now_ns_, answer);
  queue_.insert(queue_.end(), answer.begin(), answer.end());
}

std::optional<can::CanFrame> FakeBus::receive(int64_t deadline_ns) {
  while (queue_.empty()) {
    if (deadline_ns < now_ns_ || ecu_.next_cycle_ns() > deadline_ns) {
      now_ns_ = std::max(now_ns_, deadline_ns);
      return std::nullopt;
    }
    now_ns_ = std::max(now_ns_, ecu_.next_cycle_ns());
    std::vector<can::CanFrame> answer;
    ecu_.cycle(now_ns_, answer);
    queue_.insert(queue_.end(), answer.begin(), answer.end());
  }
  const can::CanFrame frame = queue_.front();
  queue_.pop_front();
  return frame;
}

}  // namespace flipnet::tools::plant::testing

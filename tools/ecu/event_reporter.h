// The non-real-time side of the loop's event ring: a thread that wakes every 20 ms, pops what
// the loop pushed and prints it to stderr, naming states, faults and inputs. Deadline misses and
// skipped periods are summed and printed at most once a second, so a bad minute cannot flood the
// log (the exact counts are in the summary).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "runtime/can/io_binding.h"
#include "runtime/control/control_loop.h"

namespace flipnet::tools::ecu {

// "stale input (LK_Sensors.LateralError), bus-off": a fault set in words.
std::string describe_faults(uint32_t faults, uint32_t input, const can::IoBinding& binding,
                            const control::InputCheck& check);

class EventReporter {
 public:
  EventReporter(control::LoopEventRing& ring, const can::IoBinding& binding,
                const control::InputCheck& check, bool quiet)
      : ring_(ring), binding_(binding), check_(check), quiet_(quiet) {}
  ~EventReporter() { stop(); }

  void start(int64_t start_ns);  // times print relative to start_ns (CLOCK_MONOTONIC)
  void stop();                   // drains what is left, then joins

 private:
  void run();
  void drain(bool final_drain);
  void print(const control::LoopEvent& event);
  void flush_misses(bool force);

  control::LoopEventRing& ring_;
  const can::IoBinding& binding_;
  const control::InputCheck& check_;
  bool quiet_;
  int64_t start_ns_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  uint64_t pending_misses_ = 0;
  int64_t worst_late_ns_ = 0;
  uint64_t pending_skipped_ = 0;
  int64_t last_miss_print_ns_ = 0;
};

}  // namespace flipnet::tools::ecu

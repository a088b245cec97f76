#include "tools/ecu/event_reporter.h"

#include <chrono>
#include <cstdio>

#include "ports/linux/monotonic_clock.h"
#include "ports/linux/stop_signal.h"

namespace flipnet::tools::ecu {

std::string describe_faults(uint32_t faults, uint32_t input, const can::IoBinding& binding,
                            const control::InputCheck& check) {
  std::string text;
  for (uint32_t b = 0; b < control::kFaultBitCount; ++b) {
    const uint32_t bit = 1u << b;
    if ((faults & bit) == 0) continue;
    if (!text.empty()) text += ", ";
    text += control::fault_bit_name(bit);
    if ((bit == control::kFaultStaleInput || bit == control::kFaultInvalidInput) &&
        input != control::kNoInput && binding.has_names()) {
      const uint32_t s = check.signal_of_slot(input);
      text += std::string(" (") + binding.message_name(binding.signals[s].message_index) + "." +
              binding.signal_name(s) + ")";
    }
  }
  return text;
}

namespace {

// Why a fault-free cycle moved the state on.
const char* progress_reason(control::EcuState to) {
  switch (to) {
    case control::EcuState::kWarmup:
      return "every input received, window filling";
    case control::EcuState::kRun:
      return "window full, fault-free cycles";
    default:
      return "";
  }
}

}  // namespace

void EventReporter::start(int64_t start_ns) {
  start_ns_ = start_ns;
  last_miss_print_ns_ = start_ns;
  // Stop signals belong to the loop thread: delivered here, they would leave it asleep. The
  // thread inherits the blocked mask; the caller's is restored at once.
  linux_port::set_stop_signals_blocked(true);
  thread_ = std::thread([this] { run(); });
  linux_port::set_stop_signals_blocked(false);
}

void EventReporter::stop() {
  if (!thread_.joinable()) return;
  stopping_.store(true);
  thread_.join();
}

void EventReporter::run() {
  while (!stopping_.load()) {
    drain(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  drain(true);
}

void EventReporter::drain(bool final_drain) {
  control::LoopEvent event;
  while (ring_.pop(&event)) print(event);
  flush_misses(final_drain);
}

void EventReporter::print(const control::LoopEvent& event) {
  switch (event.kind) {
    case control::LoopEventKind::kStateChange:
      flush_misses(true);
      if (!quiet_)
        std::fprintf(stderr, "flipnet-ecu: %9.3f s cycle %llu: %s -> %s (%s)\n",
                     static_cast<double>(event.time_ns - start_ns_) * 1e-9,
                     static_cast<unsigned long long>(event.cycle), ecu_state_name(event.from),
                     ecu_state_name(event.to),
                     event.faults == 0
                         ? progress_reason(event.to)
                         : describe_faults(event.faults, event.input, binding_, check_).c_str());
      break;
    case control::LoopEventKind::kDeadlineMiss:
      pending_misses_ += event.count;
      if (event.value > worst_late_ns_) worst_late_ns_ = event.value;
      break;
    case control::LoopEventKind::kSkippedPeriods:
      pending_skipped_ += static_cast<uint64_t>(event.value);
      break;
  }
}

void EventReporter::flush_misses(bool force) {
  if (pending_misses_ == 0 && pending_skipped_ == 0) return;
  const int64_t now = linux_port::monotonic_ns();
  if (!force && now - last_miss_print_ns_ < 1000000000) return;
  if (!quiet_)
    std::fprintf(stderr,
                 "flipnet-ecu: %9.3f s warning: %llu deadline misses (worst %.1f us late), %llu "
                 "periods skipped\n",
                 static_cast<double>(now - start_ns_) * 1e-9,
                 static_cast<unsigned long long>(pending_misses_),
                 static_cast<double>(worst_late_ns_) * 1e-3,
                 static_cast<unsigned long long>(pending_skipped_));
  pending_misses_ = 0;
  pending_skipped_ = 0;
  worst_late_ns_ = 0;
  last_miss_print_ns_ = now;
}

}  // namespace flipnet::tools::ecu

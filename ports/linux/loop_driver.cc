#include "ports/linux/loop_driver.h"

#include <poll.h>
#include <sys/resource.h>
#include <time.h>

#include <cerrno>

#include "ports/linux/monotonic_clock.h"
#include "ports/linux/stop_signal.h"
#include "runtime/control/period_schedule.h"

namespace flipnet::linux_port {
namespace {

timespec to_timespec(int64_t ns) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(ns / 1000000000);
  t.tv_nsec = static_cast<long>(ns % 1000000000);
  return t;
}

// Sleeps until the absolute monotonic time `wake_ns`; false when a stop was requested first or
// the call failed (*error set). A signal landing between the check and the call is seen at the
// next wake, at most one period late: clock_nanosleep cannot unblock signals atomically.
bool sleep_until(int64_t wake_ns, int* error) {
  const timespec wake = to_timespec(wake_ns);
  while (!stop_requested()) {
    const int result = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
    if (result == 0) return true;
    if (result != EINTR) {
      *error = result;
      return false;
    }
  }
  return false;
}

long thread_page_faults() {
  rusage usage{};
  if (getrusage(RUSAGE_THREAD, &usage) != 0) return -1;
  return usage.ru_minflt + usage.ru_majflt;
}

class FaultMark {
 public:
  explicit FaultMark(uint64_t after) : after_(after) {}
  void on_cycle(uint64_t cycles) {
    if (!marked_ && cycles >= after_) {
      base_ = thread_page_faults();
      marked_ = true;
    }
  }
  long since_mark() const {
    if (!marked_ || base_ < 0) return -1;
    const long now = thread_page_faults();
    return now < 0 ? -1 : now - base_;
  }

 private:
  uint64_t after_;
  bool marked_ = false;
  long base_ = -1;
};

bool past(int64_t end_ns, int64_t now_ns) {
  return end_ns != 0 && now_ns >= end_ns;
}

void run_periodic(control::ControlLoop& loop, const DriverConfig& config, int64_t end_ns,
                  FaultMark& mark, DriverResult* result) {
  MonotonicClock clock;
  control::PeriodSchedule schedule;
  schedule.start(clock.now_ns() + config.period_ns, config.period_ns);
  while (!past(end_ns, schedule.next_wake_ns())) {
    if (!sleep_until(schedule.next_wake_ns(), &result->error)) {
      if (result->error != 0) result->failed_call = "clock_nanosleep";
      return;
    }
    const int64_t woke = clock.now_ns();
    loop.drain();
    loop.run_cycle(schedule.next_wake_ns(), woke);
    mark.on_cycle(loop.statistics().cycles);
    const int64_t done = clock.now_ns();
    loop.note_skipped_periods(schedule.advance(done), done);
  }
}

void run_triggered(control::ControlLoop& loop, const CanSocket& socket, const DriverConfig& config,
                   int64_t end_ns, FaultMark& mark, DriverResult* result) {
  MonotonicClock clock;
  int64_t timeout_at = clock.now_ns() + config.period_ns;
  pollfd wait{};
  wait.fd = socket.native_handle();
  wait.events = POLLIN;
  while (!stop_requested()) {
    int64_t now = clock.now_ns();
    if (past(end_ns, now)) return;
    const int64_t wait_until = end_ns != 0 && end_ns < timeout_at ? end_ns : timeout_at;
    if (now < wait_until) {
      const timespec left = to_timespec(wait_until - now);
      wait.revents = 0;
      const int ready = ppoll(&wait, 1, &left, nullptr);
      if (ready < 0 && errno != EINTR) {
        result->error = errno;
        result->failed_call = "ppoll";
        return;
      }
      if (stop_requested()) return;
    }
    const int64_t woke = clock.now_ns();
    const control::DrainResult drained = loop.drain();
    if (drained.triggered) {
      loop.run_cycle(drained.trigger_ns < woke ? drained.trigger_ns : woke, woke);
      timeout_at = woke + config.period_ns;
    } else if (woke >= timeout_at) {
      loop.note_timeout_cycle();
      loop.run_cycle(timeout_at, woke);
      // Stay on the timeout grid after a late wake, without a burst of timeout cycles.
      timeout_at += config.period_ns;
      if (timeout_at <= woke) timeout_at = woke + config.period_ns;
    } else if (drained.frames == 0 && (wait.revents & (POLLERR | POLLHUP)) != 0) {
      // An error condition (link down) keeps the socket readable with nothing to read: wait out
      // a tenth of the period instead of spinning on it.
      if (!sleep_until(woke + config.period_ns / 10, &result->error) && result->error != 0) {
        result->failed_call = "clock_nanosleep";
        return;
      }
    }
    mark.on_cycle(loop.statistics().cycles);
  }
}

}  // namespace

DriverResult run_control_loop(control::ControlLoop& loop, const CanSocket& socket,
                              const DriverConfig& config) {
  DriverResult result;
  MonotonicClock clock;
  result.start_ns = clock.now_ns();
  const int64_t end_ns = config.duration_ns > 0 ? result.start_ns + config.duration_ns : 0;
  FaultMark mark(config.fault_mark_after_cycles);
  loop.begin(result.start_ns);
  if (config.triggered) {
    run_triggered(loop, socket, config, end_ns, mark, &result);
  } else {
    run_periodic(loop, config, end_ns, mark, &result);
  }
  result.page_faults_after_warmup = mark.since_mark();
  result.end_ns = clock.now_ns();
  result.stopped_by_signal = stop_signal_number() != 0;
  return result;
}

}  // namespace flipnet::linux_port

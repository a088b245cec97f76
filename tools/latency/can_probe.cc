#include "tools/latency/can_probe.h"

#include <poll.h>

#include <algorithm>
#include <memory>

#include "ports/linux/can_socket.h"
#include "ports/linux/monotonic_clock.h"
#include "ports/linux/realtime_to_monotonic.h"
#include "tools/can_peer/sensor_frames.h"
#include "tools/common/tool_error.h"
#include "tools/latency/absolute_sleep.h"
#include "tools/latency/can_target.h"

namespace flipnet::tools::latency {
namespace {

namespace lp = linux_port;

constexpr size_t kBatch = 16;

struct Outcome {
  bool answered = false;
  bool own_seen = false;
  int64_t latency_ns = -1;
  int64_t from_send_ns = -1;
};

bool same_id(const can::CanFrame& frame, const blob::MessageRecord& record) {
  return frame.id == record.id && frame.extended == record.extended;
}

void open_socket(lp::CanSocket& socket, const CanProbeConfig& config,
                 const std::vector<lp::CanRxId>& ids, bool needs_fd) {
  lp::CanSocketConfig c;
  c.interface = config.interface.c_str();
  c.rx_ids = {ids.data(), ids.size()};
  c.needs_fd = needs_fd;
  const lp::CanPortError error = socket.open(c);
  if (!error.ok()) {
    char text[256];
    throw ToolError(std::string("--can: ") + lp::format_can_port_error(error, text, sizeof text));
  }
}

// The two sockets and the exchange itself. The sender has no receive filter; the receiver takes
// our own sensor frames (looped back by the CAN core, which a socket never gets of its own
// sends) and the ECU's actuator frames, each with its kernel stamp.
class Exchanger {
 public:
  Exchanger(const can::IoBinding& binding, const InputRows& rows, const CanProbeConfig& config,
            CanProbeRun* run)
      : binding_(binding),
        config_(config),
        run_(run),
        sensors_(sensor_messages(binding, config.trigger)) {
    std::vector<lp::CanRxId> all;
    bool needs_fd = false;
    for (uint32_t m = 0; m < binding.message_count; ++m) {
      all.push_back({binding.messages[m].id, binding.messages[m].extended != 0});
      needs_fd = needs_fd || binding.messages[m].fd != 0;
      if (!binding.is_receive(m)) ++send_count_;
    }
    open_socket(tx_, config, {}, needs_fd);
    open_socket(rx_, config, all, needs_fd);
    // Every row's frames encoded now: the exchange only stamps E2E and sends.
    table_.resize(rows.count() * sensors_.count());
    for (size_t r = 0; r < rows.count(); ++r)
      run->values_moved_into_range +=
          sensors_.encode(rows.row(r), rows.width, &table_[r * sensors_.count()]);
    rows_ = rows.count();
  }

  Outcome exchange(size_t row, int64_t timeout_ns);
  uint64_t missing_stamps() const { return rx_.counters().rx_missing_timestamps; }
  // Actuator frames read so far, answers or not: one proves the ECU's loop runs, and so that its
  // socket, opened before the loop, gets every frame we send from then on.
  uint64_t ecu_frames() const { return ecu_frames_; }

 private:
  void drain_unexpected();
  void send_frames(size_t row, int64_t* sent_ns, int64_t* sent_realtime_ns, bool* sent);

  const can::IoBinding& binding_;
  const CanProbeConfig& config_;
  CanProbeRun* run_;
  SensorFrames sensors_;
  lp::CanSocket tx_, rx_;
  std::vector<can::CanFrame> table_;
  size_t rows_ = 0;
  uint32_t send_count_ = 0;
  uint64_t ecu_frames_ = 0;
  lp::ReceivedCanFrame batch_[kBatch] = {};
};

// Frames queued before an exchange answer none of ours: a late answer, or a timeout cycle.
void Exchanger::drain_unexpected() {
  while (true) {
    const lp::CanReceiveResult got = rx_.receive({batch_, kBatch});
    for (size_t i = 0; i < got.frames; ++i) {
      const uint32_t m = binding_.find_message(batch_[i].frame.id, batch_[i].frame.extended != 0);
      if (m != can::kNoMessage && !binding_.is_receive(m)) {
        ++run_->unexpected_frames;
        ++ecu_frames_;
      }
    }
    if (got.frames == 0 && !got.bound_reached) return;
  }
}

// sent_ns (CLOCK_MONOTONIC) times the wait; sent_realtime_ns is on the kernel stamps' clock, so
// from_send needs no conversion between the two (their offset, read in UML, can be a millisecond
// off: enough to make the interval negative).
void Exchanger::send_frames(size_t row, int64_t* sent_ns, int64_t* sent_realtime_ns, bool* sent) {
  can::CanFrame frames[blob::kMaxIoMessages];
  const can::CanFrame* encoded = &table_[(row % rows_) * sensors_.count()];
  const uint32_t last = sensors_.count() - 1;
  *sent = true;
  for (uint32_t i = 0; i <= last; ++i) {
    frames[i] = encoded[i];
    sensors_.protect(i, frames[i]);
    if (i == last) {
      *sent_ns = lp::monotonic_ns();
      *sent_realtime_ns = lp::clock_ns(CLOCK_REALTIME);
    }
    if (tx_.send(frames[i]) != lp::CanIoStatus::kOk) {
      ++run_->send_failures;
      *sent = false;
    } else {
      ++run_->frames_sent;
    }
  }
}

Outcome Exchanger::exchange(size_t row, int64_t timeout_ns) {
  Outcome out;
  drain_unexpected();
  int64_t sent_ns = 0, sent_realtime_ns = 0;
  bool sent = false;
  send_frames(row, &sent_ns, &sent_realtime_ns, &sent);
  if (!sent) return out;
  const blob::MessageRecord& trigger = binding_.messages[config_.trigger];
  bool seen[blob::kMaxIoMessages] = {};
  uint32_t pending = send_count_;
  int64_t own_stamp = 0, last_stamp = 0;
  pollfd wait{};
  wait.fd = rx_.native_handle();
  wait.events = POLLIN;
  const int64_t deadline = sent_ns + timeout_ns;
  while (pending > 0) {
    const int64_t now = lp::monotonic_ns();
    if (now >= deadline) break;
    timespec left{};
    left.tv_sec = static_cast<time_t>((deadline - now) / 1000000000);
    left.tv_nsec = static_cast<long>((deadline - now) % 1000000000);
    if (ppoll(&wait, 1, &left, nullptr) <= 0) continue;
    const lp::CanReceiveResult got = rx_.receive({batch_, kBatch});
    for (size_t i = 0; i < got.frames && pending > 0; ++i) {
      const lp::ReceivedCanFrame& f = batch_[i];
      if (!out.own_seen && same_id(f.frame, trigger)) {
        out.own_seen = true;
        own_stamp = f.realtime_ns;
        continue;
      }
      const uint32_t m = binding_.find_message(f.frame.id, f.frame.extended != 0);
      if (m == can::kNoMessage || binding_.is_receive(m)) continue;
      ++ecu_frames_;
      // Stamped before our trigger left: the ECU sent it for an earlier cycle.
      const bool early =
          out.own_seen ? f.realtime_ns < own_stamp : f.realtime_ns < sent_realtime_ns;
      if (early || seen[m]) {
        ++run_->unexpected_frames;
        continue;
      }
      seen[m] = true;
      --pending;
      last_stamp = std::max(last_stamp, f.realtime_ns);
    }
  }
  if (pending > 0) return out;
  out.answered = true;
  out.from_send_ns = last_stamp - sent_realtime_ns;
  if (out.own_seen) out.latency_ns = last_stamp - own_stamp;
  return out;
}

void record(const Outcome& o, bool measured, size_t k, CanProbeRun* run) {
  if (o.answered) ++run->answered_total;
  if (!measured) {
    if (!o.answered) ++run->warmup_lost;
    return;
  }
  if (!o.answered) {
    ++run->lost;
    return;
  }
  if (!o.own_seen) ++run->own_frames_missing;
  run->latency_ns[k] = o.latency_ns;
  run->from_send_ns[k] = o.from_send_ns;
}

}  // namespace

CanProbeRun::CanProbeRun(size_t steps) : latency_ns(steps, -1), from_send_ns(steps, -1) {}

void run_can_probe(const can::IoBinding& binding, const InputRows& rows,
                   const CanProbeConfig& config, CanProbeRun* run) {
  // On the heap: the two sockets hold their receive buffers (about 20 KB).
  auto exchanger = std::make_unique<Exchanger>(binding, rows, config, run);
  size_t row = 0;
  // Connect: exchanges until the ECU's first actuator frame, whatever cycle sent it, then one
  // more. An ECU that opened its socket after our trigger answers it with a timeout cycle, and
  // one that joined our stream mid-way rejects the first frame it sees by E2E; after the extra
  // exchange its check is in step with our counters. No connect exchange counts as an answer:
  // none can be told from a timeout cycle's frame.
  const int64_t connect_start = lp::monotonic_ns();
  while (exchanger->ecu_frames() == 0) {
    ++run->connect_attempts;
    exchanger->exchange(row++, config.peer_timeout_ns);
    if (exchanger->ecu_frames() == 0 &&
        lp::monotonic_ns() - connect_start >= config.connect_timeout_ns)
      throw ToolError("--can " + config.interface + ": no answer from the ECU within " +
                      std::to_string(config.connect_timeout_ns / 1000000) + " ms (" +
                      std::to_string(run->frames_sent) + " sensor frames sent, " +
                      std::to_string(run->send_failures) + " failed): is flipnet-ecu --trigger " +
                      binding.message_name(config.trigger) + " running on " + config.interface +
                      "?");
  }
  ++run->connect_attempts;
  exchanger->exchange(row++, config.peer_timeout_ns);
  const size_t total = config.warmup + config.steps;
  const size_t stride = static_cast<size_t>(std::max<int64_t>(1, 250000000 / config.period_ns));
  const bool show = config.progress != nullptr && config.progress->enabled();
  ResourceSample before;
  ExcludedCost excluded;
  uint64_t warmup_skips = 0;
  int64_t next = lp::monotonic_ns() + config.period_ns;
  for (size_t i = 0; i < total; ++i) {
    const bool measured = i >= config.warmup;
    const size_t k = i - config.warmup;
    if (i == config.warmup) {
      before = sample_resources();
      lp::start_counting_heap_calls();
    }
    if (measured && show && k % stride == 0) report_progress(*config.progress, k, &excluded);
    if (config.evictor != nullptr) config.evictor->evict();
    sleep_until_ns(next);
    record(exchanger->exchange(row++, config.peer_timeout_ns), measured, k, run);
    next = next_grid_point(next + config.period_ns, config.period_ns, lp::monotonic_ns(),
                           measured ? &run->skipped_periods : &warmup_skips);
  }
  run->heap = lp::stop_counting_heap_calls();
  run->after = sample_resources();
  run->faults = faults_between(before, run->after);
  excluded.remove_from(&run->faults, &run->heap);
  run->missing_kernel_stamps = exchanger->missing_stamps();
  if (config.progress != nullptr) config.progress->finish();
}

}  // namespace flipnet::tools::latency

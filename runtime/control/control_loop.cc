#include "runtime/control/control_loop.h"

#include <cmath>

#include "runtime/control/status_frame.h"

namespace flipnet::control {
namespace {

bool id_is_valid(uint32_t id, bool extended) {
  return id <= (extended ? can::kMaxExtendedId : can::kMaxStandardId);
}

}  // namespace

Status ControlLoop::check_config(const LoopConfig& config) const {
  if (config.deadline_ns <= 0) return Status::Error(ErrorCode::kBadArgument, "deadline");
  if (config.max_drain_frames == 0)
    return Status::Error(ErrorCode::kBadArgument, "frames drained per cycle");
  const SafeAction& safe = config.safe_action;
  const bool fixed = safe.kind == SafeActionKind::kFixed;
  if (fixed && safe.count != action_dim_)
    return Status::Error(ErrorCode::kBadArgument, "safe action values (count)", safe.count);
  // Zero is what kZero sends, and what kHold sends before the first policy action: each value
  // must go out as it is, never clamped into a different command.
  for (uint32_t i = 0; i < binding_->signal_count; ++i) {
    const blob::SignalRecord& s = binding_->signals[i];
    if (binding_->is_receive(s.message_index)) continue;
    const float v = fixed ? safe.values[s.model_index] : 0.0f;
    const bool outside = can::has_range(s.layout) && (v < static_cast<float>(s.layout.minimum) ||
                                                      v > static_cast<float>(s.layout.maximum));
    if (!std::isfinite(v) || outside)
      return Status::Error(ErrorCode::kBadArgument,
                           fixed ? "safe action value outside its signal"
                                 : "safe action zero outside its signal (give values)",
                           s.model_index);
  }
  if (config.send_status) {
    if (!id_is_valid(config.status_id, config.status_extended))
      return Status::Error(ErrorCode::kBadCanId, "status frame id");
    if (binding_->find_message(config.status_id, config.status_extended) != can::kNoMessage)
      return Status::Error(ErrorCode::kIoDuplicateMessage, "status frame id (bound message)");
  }
  if (config.trigger_message != can::kNoMessage &&
      (config.trigger_message >= binding_->message_count ||
       !binding_->is_receive(config.trigger_message)))
    return Status::Error(ErrorCode::kBadArgument, "trigger (not a receive message)",
                         config.trigger_message);
  return Status::Ok();
}

Status ControlLoop::init(Policy& policy, const can::IoBinding& binding, const LoopConfig& config,
                         CanTransport& transport, Clock& clock, LoopEventRing* events) {
  if (policy.model() == nullptr || !binding.prepared())
    return Status::Error(ErrorCode::kNotInitialized, "ControlLoop::init");
  policy_ = &policy;
  binding_ = &binding;
  action_dim_ = policy.model()->action_dim;
  obs_len_ = policy.model()->obs_len;
  FLIPNET_RETURN_IF_ERROR(check_config(config));
  config_ = config;
  transport_ = &transport;
  clock_ = &clock;
  events_ = events;
  FLIPNET_RETURN_IF_ERROR(slots_.init(binding));
  FLIPNET_RETURN_IF_ERROR(action_frames_.init(binding));
  FLIPNET_RETURN_IF_ERROR(input_check_.init(binding, config.stale_ns, config.e2e_fault_limit));
  supervisor_.init(config.supervisor);
  stats_.init();
  policy.reset();
  has_policy_action_ = false;
  trigger_missing_ = false;
  has_miss_event_ = false;
  pending_misses_ = 0;
  pending_worst_late_ns_ = 0;
  alive_ = 0;
  timing_started_ = false;
  return Status::Ok();
}

DrainResult ControlLoop::drain() {
  DrainResult result;
  const uint32_t batch = static_cast<uint32_t>(sizeof rx_ / sizeof rx_[0]);
  // The bound counts messages read, not data frames: a batch may hold only error frames (the
  // port keeps those for the bus state), and the data behind them must still be reached.
  uint32_t read = 0;
  bool more = true;
  while (more && read < config_.max_drain_frames) {
    const uint32_t room = config_.max_drain_frames - read;
    const uint32_t asked = room < batch ? room : batch;
    const size_t got = transport_->receive({rx_, asked}, &more);
    read += more ? asked : static_cast<uint32_t>(got);
    for (size_t i = 0; i < got; ++i) {
      const ReceivedFrame& in = rx_[i];
      ++stats_.frames_received;
      uint32_t m = can::kNoMessage;
      const can::FrameVerdict verdict = slots_.accept(in.frame, in.received_ns, &m);
      switch (verdict) {
        case can::FrameVerdict::kUpdated:
          ++stats_.frames_accepted;
          if (binding_->has_e2e(m)) input_check_.note_e2e_result(m, true);
          if (m == config_.trigger_message && !result.triggered) {
            result.triggered = true;
            result.trigger_ns = in.received_ns;
          }
          break;
        case can::FrameVerdict::kNotBound:
          ++stats_.frames_not_bound;
          break;
        case can::FrameVerdict::kWrongFormat:
          ++stats_.frames_wrong_format;
          break;
        case can::FrameVerdict::kE2eRejected:
          ++stats_.e2e_rejections;
          input_check_.note_e2e_result(m, false);
          break;
      }
    }
    result.frames += static_cast<uint32_t>(got);
  }
  if (more) ++stats_.drain_bound_hits;
  return result;
}

void ControlLoop::account_time(int64_t now_ns) {
  if (timing_started_ && now_ns > last_time_ns_)
    stats_.time_in_state_ns[static_cast<uint32_t>(supervisor_.state())] += now_ns - last_time_ns_;
  if (!timing_started_ || now_ns > last_time_ns_) last_time_ns_ = now_ns;
  timing_started_ = true;
}

void ControlLoop::run_cycle(int64_t start_ns, int64_t woke_ns) {
  account_time(start_ns);
  const uint64_t cycle = stats_.cycles++;
  stats_.wake_latency.record(woke_ns - start_ns, cycle);
  const EcuState before = supervisor_.state();

  // Inputs and the bus.
  const int64_t compute_start = clock_->now_ns();
  const InputVerdict inputs = input_check_.check(slots_, woke_ns);
  uint32_t faults = inputs.faults;
  // No new observation: nothing to step on (the held one must not enter the window twice).
  const bool no_trigger = trigger_missing_;
  if (no_trigger) faults |= kFaultNoTrigger;
  trigger_missing_ = false;
  const TransportHealth health = transport_->health();
  if (health.bus_state >= 3) faults |= kFaultBusOff;
  if (!health.link_up) faults |= kFaultLinkDown;
  if (inputs.all_received) stats_.input_age.record(inputs.oldest_age_ns, cycle);

  // The policy. Input faults clear the window: history with a hole in it is not history.
  bool action_ready = false;
  if ((faults & kInputFaults) != 0) {
    if (policy_->steps_since_reset() > 0) {
      policy_->reset();
      ++stats_.policy_resets;
    }
  } else if (!no_trigger) {
    const Status stepped = policy_->step(slots_.values(), {action_, action_dim_});
    if (stepped.ok()) {
      action_ready = true;
    } else if (stepped.code == ErrorCode::kNonFiniteOutput) {
      faults |= kFaultNonFiniteOutput;
      ++stats_.non_finite_outputs;
    } else {
      faults |= kFaultInvalidInput;  // kNonFiniteInput: the range check let a value through
    }
  }
  const bool window_full = policy_->steps_since_reset() >= obs_len_;
  const int64_t ready_ns = clock_->now_ns();
  stats_.compute_time.record(ready_ns - compute_start, cycle);
  if (ready_ns > start_ns + config_.deadline_ns) {
    faults |= kFaultDeadlineMissed;
    ++stats_.deadline_misses;
    note_miss(cycle, start_ns, ready_ns - (start_ns + config_.deadline_ns));
  }

  const SupervisorDecision decision =
      supervisor_.on_cycle({faults, inputs.all_received, window_full});
  // Inputs that never arrived are INIT's condition, not staleness.
  if ((faults & kFaultStaleInput) != 0 && before != EcuState::kInit) ++stats_.stale_cycles;
  if ((faults & kFaultInvalidInput) != 0) ++stats_.invalid_input_cycles;
  if ((faults & kFaultE2e) != 0) ++stats_.e2e_fault_cycles;
  if ((faults & kFaultBusOff) != 0) ++stats_.bus_off_cycles;
  if ((faults & kFaultLinkDown) != 0) ++stats_.link_down_cycles;

  if (decision.send_policy_action && action_ready) {
    ++stats_.policy_cycles;
    for (uint32_t i = 0; i < action_dim_; ++i) last_policy_[i] = action_[i];
    has_policy_action_ = true;
    send_action({action_, action_dim_});
  } else {
    ++stats_.safe_cycles;
    fill_safe_action(config_.safe_action, {last_policy_, has_policy_action_ ? action_dim_ : 0u},
                     {safe_, action_dim_});
    send_action({safe_, action_dim_});
  }
  send_status();
  stats_.cycle_time.record(clock_->now_ns() - woke_ns, cycle);

  const EcuState after = decision.state;
  ++stats_.cycles_in_state[static_cast<uint32_t>(after)];
  if (after != before) {
    if (stats_.transition_count < LoopStatistics::kKeptTransitions)
      stats_.transitions[stats_.transition_count] = {cycle, start_ns, before, after,
                                                     decision.faults};
    ++stats_.transition_count;
    LoopEvent change;
    change.kind = LoopEventKind::kStateChange;
    change.from = before;
    change.to = after;
    change.faults = decision.faults;
    change.input = inputs.first_bad;
    change.cycle = cycle;
    change.time_ns = start_ns;
    emit(change);
  }
}

void ControlLoop::send_action(Span<const float> action) {
  can::EncodeReport report;
  // The binding was validated at prepare and NaN is filtered above, so this cannot fail; a
  // failure still sends nothing rather than half a command.
  if (!action_frames_.encode_actions(action, {tx_, blob::kMaxIoMessages}, &report).ok()) return;
  stats_.clamped_actions += report.clamped_count;
  for (uint32_t f = 0; f < report.frame_count; ++f) {
    if (transport_->send(tx_[f])) {
      ++stats_.frames_sent;
    } else {
      ++stats_.frames_dropped;
    }
  }
}

void ControlLoop::send_status() {
  if (!config_.send_status) return;
  const TransportHealth health = transport_->health();
  StatusReport report;
  report.state = supervisor_.state();
  report.bus_state = health.bus_state;
  report.alive = alive_++;
  report.deadline_misses = stats_.deadline_misses;
  report.stale_cycles = stats_.stale_cycles;
  report.e2e_rejections = stats_.e2e_rejections;
  report.drops = health.rx_dropped + health.tx_dropped;
  if (transport_->send(make_status_frame(report, config_.status_id, config_.status_extended))) {
    ++stats_.frames_sent;
  } else {
    ++stats_.frames_dropped;
  }
}

void ControlLoop::note_skipped_periods(uint64_t skipped, int64_t now_ns) {
  if (skipped == 0) return;
  stats_.skipped_periods += skipped;
  LoopEvent event;
  event.kind = LoopEventKind::kSkippedPeriods;
  event.from = event.to = supervisor_.state();
  event.cycle = stats_.cycles;
  event.time_ns = now_ns;
  event.value = static_cast<int64_t>(skipped);
  emit(event);
}

void ControlLoop::send_final_safe_action() {
  supervisor_.stop();
  send_status();
  fill_safe_action(config_.safe_action, {last_policy_, has_policy_action_ ? action_dim_ : 0u},
                   {safe_, action_dim_});
  send_action({safe_, action_dim_});
}

void ControlLoop::begin(int64_t start_ns) {
  timing_started_ = false;
  account_time(start_ns);
}

void ControlLoop::finish(int64_t end_ns) {
  account_time(end_ns);
}

void ControlLoop::note_miss(uint64_t cycle, int64_t start_ns, int64_t late_ns) {
  // One event per kMissEventCycles cycles at most, carrying how many misses it stands for: a
  // storm of misses must not crowd the state changes out of the ring.
  ++pending_misses_;
  if (late_ns > pending_worst_late_ns_) pending_worst_late_ns_ = late_ns;
  if (has_miss_event_ && cycle - last_miss_event_cycle_ < kMissEventCycles) return;
  LoopEvent miss;
  miss.kind = LoopEventKind::kDeadlineMiss;
  miss.from = miss.to = supervisor_.state();
  miss.cycle = cycle;
  miss.time_ns = start_ns;
  miss.value = pending_worst_late_ns_;
  miss.count = pending_misses_;
  emit(miss);
  has_miss_event_ = true;
  last_miss_event_cycle_ = cycle;
  pending_misses_ = 0;
  pending_worst_late_ns_ = 0;
}

void ControlLoop::emit(const LoopEvent& event) {
  if (events_ != nullptr) events_->push(event);
}

}  // namespace flipnet::control

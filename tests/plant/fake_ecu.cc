#include "tests/plant/fake_ecu.h"

#include <algorithm>
#include <stdexcept>

namespace flipnet::tools::plant::testing {
namespace {

constexpr size_t kMaxActions = 8;

}  // namespace

FakeEcu::FakeEcu(const std::string& blob_path, FakeEcuOptions options) : options_(options) {
  char error[256] = {};
  if (!loaded_.load(blob_path.c_str(), true, error, sizeof error)) throw std::runtime_error(error);
  if (!can::prepare_io_binding(loaded_.view(), loaded_.model(), &io_).ok() ||
      !slots_.init(io_).ok() || !sender_.init(io_).ok() || loaded_.model().action_dim > kMaxActions)
    throw std::runtime_error(blob_path + ": no usable CAN binding");
  next_cycle_ns_ = options_.period_ns;
}

void FakeEcu::receive(const can::CanFrame& frame, int64_t now_ns, std::vector<can::CanFrame>& out) {
  if (slots_.accept(frame, now_ns) != can::FrameVerdict::kUpdated) return;
  triggered_ = true;
  cycle(now_ns, out);
  triggered_ = false;
}

void FakeEcu::cycle(int64_t now_ns, std::vector<can::CanFrame>& out) {
  next_cycle_ns_ = now_ns + options_.period_ns;
  ++alive_;
  float action[kMaxActions] = {};  // the safe action
  if (!slots_.all_fresh(now_ns)) {
    ++stale_cycles_;
    if (state_ != kInit && state_ != kDegraded && options_.degrades_on_stale) {
      ++degraded_entries_;
      state_ = kDegraded;
      if (options_.reset_slots_on_degraded) slots_.reset();  // on entry only
    }
    if (state_ == kDegraded) {
      loaded_.policy().reset();
      good_ = 0;
    }
    if (state_ == kRun) {  // stuck in RUN: keeps stepping on the old values
      loaded_.policy().step(slots_.values(), {action, loaded_.model().action_dim});
    }
  } else {
    float output[kMaxActions] = {};
    if (!loaded_.policy().step(slots_.values(), {output, loaded_.model().action_dim}).ok())
      throw std::runtime_error("fake ECU: policy step failed");
    if (++good_ >= options_.good_cycles_to_run) state_ = kRun;
    if (state_ == kInit) state_ = kWarmup;
    if (state_ == kRun) std::copy(output, output + kMaxActions, action);
  }
  send(action, out);
}

void FakeEcu::send(float* action, std::vector<can::CanFrame>& out) {
  const FakeEcuFaults& f = options_.faults;
  const uint64_t n = triggered_ && state_ == kRun ? ++triggered_run_cycles_ : 0;
  if (n != 0 && n == f.mute_from) options_.mute = true;
  if (options_.mute) return;
  State reported = state_;
  if (n != 0 && n == f.degraded_at) {
    reported = kDegraded;
    std::fill(action, action + kMaxActions, 0.0f);
  }
  can::CanFrame frames[4];
  can::EncodeReport report;
  if (!sender_.encode_actions({action, loaded_.model().action_dim}, {frames, 4}, &report).ok())
    throw std::runtime_error("fake ECU: encode_actions failed");
  if (n == 0 || n != f.drop_actuators_at) {
    for (uint32_t i = 0; i < report.frame_count; ++i) {
      if (n != 0 && n == f.corrupt_actuators_at) frames[i].data[3] ^= 0x01;
      out.push_back(frames[i]);
    }
  }
  // FLIPNET_Status as the lead fixed it: State 0|4, BusState 4|2, Alive 8|8, DeadlineMisses
  // 16|16, StaleCycles 32|16, E2eRejections 48|8, Drops 56|8, Intel.
  can::CanFrame status{};
  status.id = options_.status_id;
  status.length = 8;
  const uint64_t stale = std::min<uint64_t>(stale_cycles_, 0xFFFF);
  const uint32_t rejections = slots_.e2e_rejections(0);
  status.data[0] = static_cast<uint8_t>(reported);  // bus state 0: error-active
  status.data[1] = static_cast<uint8_t>(alive_ & 0xFF);
  status.data[4] = static_cast<uint8_t>(stale & 0xFF);
  status.data[5] = static_cast<uint8_t>(stale >> 8);
  status.data[6] = static_cast<uint8_t>(std::min<uint32_t>(rejections, 0xFF));
  out.push_back(status);
}

}  // namespace flipnet::tools::plant::testing

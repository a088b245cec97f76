// Fuzz target: what a CAN bus can hand the runtime. The first byte picks one of:
//  - frames: a stream of frames (any id, kind and length; optionally on a bound id with a valid
//    E2E Profile 05 header) into the ObservationSlots of a shipped model's binding;
//  - e2e: an E2E Profile 05 config, then messages through e2e_p05_check;
//  - signal: a signal layout and payload through decode_signal and encode_signal;
//  - actions: action values through the binding's ActionFrames.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

#include "runtime/blob_view.h"
#include "runtime/can/action_frames.h"
#include "runtime/can/e2e_profile05.h"
#include "runtime/can/io_binding.h"
#include "runtime/can/observation_slots.h"
#include "runtime/can/signal_codec.h"
#include "runtime/model.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using flipnet::testing::ByteReader;
namespace can = flipnet::can;

// A shipped model's binding (FLIPNET_FUZZ_BINDING_BLOB: receive messages with E2E, and the
// action message), opened once.
struct ShippedBinding {
  flipnet::testing::AlignedInput* bytes = nullptr;
  flipnet::BlobView view;
  flipnet::Model model;
  can::IoBinding binding;

  ShippedBinding() {
    std::ifstream in(FLIPNET_FUZZ_BINDING_BLOB, std::ios::binary);
    const std::vector<uint8_t> file{std::istreambuf_iterator<char>(in),
                                    std::istreambuf_iterator<char>()};
    bytes = new flipnet::testing::AlignedInput(file.data(), file.size());
    FLIPNET_FUZZ_REQUIRE(flipnet::BlobView::open({bytes->data(), bytes->size()}, &view).ok());
    FLIPNET_FUZZ_REQUIRE(flipnet::prepare_model(view, &model).ok());
    FLIPNET_FUZZ_REQUIRE(can::prepare_io_binding(view, model, &binding).ok());
  }
};

const ShippedBinding& shipped() {
  static const ShippedBinding* binding = new ShippedBinding();  // lives as long as the process
  return *binding;
}

void fuzz_frames(ByteReader& in) {
  const can::IoBinding& binding = shipped().binding;
  static can::ObservationSlots slots;
  FLIPNET_FUZZ_REQUIRE(slots.init(binding).ok());
  can::E2eP05ProtectState protect[flipnet::blob::kMaxIoMessages] = {};
  int64_t now_ns = 0;
  while (!in.empty()) {
    const uint8_t how = in.byte();
    can::CanFrame frame = {};
    uint32_t bound = can::kNoMessage;
    if ((how & 1) != 0) {  // on a bound id, with that message's kind and length
      bound = in.byte() % binding.message_count;
      const flipnet::blob::MessageRecord& m = binding.messages[bound];
      frame.id = m.id;
      frame.extended = m.extended;
      frame.fd = m.fd;
      frame.length = m.length;
    } else {
      frame.id = in.value<uint32_t>() & can::kMaxExtendedId;
      frame.extended = (how >> 1) & 1;
      frame.fd = (how >> 2) & 1;
      frame.length = static_cast<uint8_t>(in.byte() % (can::kMaxFdPayload + 1));
    }
    in.bytes(frame.data, frame.length);
    if (bound != can::kNoMessage && binding.has_e2e(bound) && (how & 8) != 0) {
      protect[bound].counter = in.byte();
      (void)can::e2e_p05_protect(binding.messages[bound].e2e, &protect[bound],
                                 {frame.data, frame.length});
    }
    now_ns += int64_t{in.byte()} * 1000000;
    uint32_t matched = 0;
    const can::FrameVerdict verdict = slots.accept(frame, now_ns, &matched);
    FLIPNET_FUZZ_REQUIRE((verdict == can::FrameVerdict::kNotBound) == (matched == can::kNoMessage));
    for (float v : slots.values()) FLIPNET_FUZZ_REQUIRE(std::isfinite(v));
  }
}

bool is_profile_status(can::E2eP05Status s) {
  switch (s) {
    case can::E2eP05Status::kOk:
    case can::E2eP05Status::kNoNewData:
    case can::E2eP05Status::kError:
    case can::E2eP05Status::kRepeated:
    case can::E2eP05Status::kOkSomeLost:
    case can::E2eP05Status::kWrongSequence:
      return true;
  }
  return false;
}

void fuzz_e2e(ByteReader& in) {
  const auto config = in.value<can::E2eP05Config>();
  if (!can::validate_e2e_p05_config(config).ok()) return;
  std::vector<uint8_t> message(config.data_length_bits / 8u);
  can::E2eP05CheckState state;
  while (!in.empty()) {
    const bool new_data = (in.byte() & 1) != 0;
    in.bytes(message.data(), message.size());
    if (!can::e2e_p05_check(config, &state, {message.data(), message.size()}, new_data).ok())
      continue;
    FLIPNET_FUZZ_REQUIRE(is_profile_status(state.status));
    if (state.status == can::E2eP05Status::kOk)
      FLIPNET_FUZZ_REQUIRE(state.counter == message[config.offset_bits / 8u + 2u]);
  }
}

void fuzz_signal(ByteReader& in) {
  const auto signal = in.value<can::SignalLayout>();
  std::vector<uint8_t> payload(in.byte() % (can::kMaxFdPayload + 1));
  in.bytes(payload.data(), payload.size());
  double physical = 0.0;
  if (!can::decode_signal(signal, {payload.data(), payload.size()}, &physical).ok()) return;
  bool clamped = false;
  (void)can::encode_signal(signal, physical, {payload.data(), payload.size()}, &clamped);
  (void)can::encode_signal(signal, in.value<double>(), {payload.data(), payload.size()}, &clamped);
}

void fuzz_actions(ByteReader& in) {
  const ShippedBinding& s = shipped();
  can::ActionFrames actions;
  FLIPNET_FUZZ_REQUIRE(actions.init(s.binding).ok());
  std::vector<float> values(s.model.action_dim);
  std::vector<can::CanFrame> frames(actions.frame_count());
  while (!in.empty()) {
    for (float& v : values) v = in.value<float>();
    can::EncodeReport report;
    if (!actions
             .encode_actions({values.data(), values.size()}, {frames.data(), frames.size()},
                             &report)
             .ok())
      continue;
    FLIPNET_FUZZ_REQUIRE(report.frame_count == actions.frame_count());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ByteReader in(data, size);
  switch (in.byte() % 4) {
    case 0:
      fuzz_frames(in);
      break;
    case 1:
      fuzz_e2e(in);
      break;
    case 2:
      fuzz_signal(in);
      break;
    default:
      fuzz_actions(in);
      break;
  }
  return 0;
}

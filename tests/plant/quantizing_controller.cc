#include "tests/plant/quantizing_controller.h"

#include <stdexcept>

#include "runtime/can/signal_codec.h"

namespace flipnet::tools::plant::testing {
namespace {

std::vector<float> quantized(const std::vector<BusMessage>& messages, std::vector<float> values) {
  for (const BusMessage& m : messages) {
    for (const BoundSignalLayout& s : m.signals)
      values.at(s.index) = through_signal(m, s, values.at(s.index));
  }
  return values;
}

}  // namespace

float through_signal(const BusMessage& message, const BoundSignalLayout& signal, float value) {
  can::CanFrame frame = message.empty_frame();
  bool clamped = false;
  double decoded = 0.0;
  if (!can::encode_signal(signal.layout, value, frame, &clamped).ok() ||
      !can::decode_signal(signal.layout, frame, &decoded).ok())
    throw std::runtime_error("codec refused " + signal.name);
  return static_cast<float>(decoded);
}

QuantizingController::QuantizingController(const std::string& blob_path, const sim::Plant& plant,
                                           const BusBinding& binding)
    : inner_(blob_path, plant), binding_(binding) {}

std::vector<float> QuantizingController::act(const std::vector<float>& observation) {
  return quantized(binding_.actuators, inner_.act(quantized(binding_.sensors, observation)));
}

}  // namespace flipnet::tools::plant::testing

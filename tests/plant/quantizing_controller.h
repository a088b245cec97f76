// flipnet-sim's in-process controller with the bus's quantization applied: each observation
// component goes through its sensor signal and each action through its actuator signal (encode,
// then decode, with the runtime's codec), so the bus loop must match it exactly, step by step.
#pragma once

#include <string>
#include <vector>

#include "tools/plant/bus_binding.h"
#include "tools/sim/policy_controller.h"

namespace flipnet::tools::plant::testing {

class QuantizingController : public sim::Controller {
 public:
  QuantizingController(const std::string& blob_path, const sim::Plant& plant,
                       const BusBinding& binding);

  void reset() override { inner_.reset(); }
  std::vector<float> act(const std::vector<float>& observation) override;

 private:
  sim::PolicyController inner_;
  const BusBinding& binding_;
};

// One value through a signal and back, as the bus carries it.
float through_signal(const BusMessage& message, const BoundSignalLayout& signal, float value);

}  // namespace flipnet::tools::plant::testing

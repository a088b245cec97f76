// The plant interface of flipnet-sim: a discrete-time system the controller closes the loop
// around. State is double; the controller sees observation() plus noise, in observation units.
// Every action passes through applied_action(): a non-finite value is an error naming the step,
// and each component is clamped to [-1, 1]. The runtime's tanh output is already in range; the
// clamp protects the plant against a baseline (LQR) that asks for more.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tools/sim/linear_quadratic.h"

namespace flipnet::tools::sim {

// One signal: `name` is its CSV column, `label` the axis label a person reads.
struct Channel {
  std::string name;
  std::string label;
};

// What a plant is, independent of its state.
struct PlantInfo {
  std::string name;  // as --plant spells it
  double dt = 0.0;   // seconds per step
  size_t default_steps = 0;
  std::vector<Channel> states;
  std::vector<Channel> observations;
  std::vector<Channel> actions;
  std::vector<double> initial_low;  // the initial state is uniform per component in [low, high]
  std::vector<double> initial_high;
};

class Plant {
 public:
  virtual ~Plant() = default;

  virtual const PlantInfo& info() const = 0;
  size_t state_dim() const { return info().states.size(); }
  size_t observation_dim() const { return info().observations.size(); }
  size_t action_dim() const { return info().actions.size(); }

  // Sets the state (state_dim finite values) and the step count to 0. Throws ToolError.
  void reset(const std::vector<double>& initial_state);
  const std::vector<double>& state() const { return state_; }
  size_t step() const { return step_; }  // advances since reset: the index of the coming step

  // Noise-free observation of the current state (or of `state`), in observation units.
  std::vector<double> observation() const { return observe(state_); }
  std::vector<double> observation_of(const std::vector<double>& state) const {
    return observe(state);
  }
  // Cost of taking `action` in the current state.
  double stage_cost(const std::vector<double>& action) const;
  // Applies `action` for one step of dt.
  void advance(const std::vector<double>& action);

  // `action` checked (action_dim finite values, else ToolError naming the step) and clamped.
  std::vector<double> applied_action(const std::vector<double>& action) const;

  // The inverse of the observation map (undoes unit scaling), for a controller that needs the
  // state.
  virtual std::vector<double> state_from_observation(const std::vector<double>& obs) const = 0;
  // Linearization at the origin and the stage cost's weights.
  virtual LinearQuadratic linearization() const = 0;

 protected:
  virtual std::vector<double> observe(const std::vector<double>& state) const = 0;
  // `action` is already clamped.
  virtual double cost(const std::vector<double>& state,
                      const std::vector<double>& action) const = 0;
  virtual std::vector<double> next_state(const std::vector<double>& state,
                                         const std::vector<double>& action) const = 0;

 private:
  std::vector<double> state_;
  size_t step_ = 0;
};

}  // namespace flipnet::tools::sim

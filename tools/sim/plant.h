// The plants of flipnet-sim: the interface a controller closes the loop around, and the two
// plants --plant can name.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace flipnet::tools::sim {

// A plant's linearization at the origin together with the quadratic weights of its stage cost:
// x' = A x + B u, cost x'Qx + u'Ru. This is all the LQR baseline needs to know about a plant.
struct LinearQuadratic {
  Eigen::MatrixXd a;  // state_dim x state_dim
  Eigen::MatrixXd b;  // state_dim x action_dim, per unit of network action u
  Eigen::MatrixXd q;  // state_dim x state_dim
  Eigen::MatrixXd r;  // action_dim x action_dim
};

// The plant interface of flipnet-sim: a discrete-time system the controller closes the loop
// around. State is double; the controller sees observation() plus noise, in observation units.
// Every action passes through applied_action(): a non-finite value is an error naming the step,
// and each component is clamped to [-1, 1]. The runtime's tanh output is already in range; the
// clamp protects the plant against a baseline (LQR) that asks for more.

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

// The double integrator: a point mass pushed along a line. State (p [m], v [m/s]), action
// a = clamp(u) [m/s^2], explicit Euler with dt = 0.1 s:
//   p' = p + dt v,   v' = v + dt a,   stage cost p^2 + 0.1 v^2 + 0.01 a^2.
// Observed as (p, v). Initial p in [-2, 2] m, v in [-1, 1] m/s. The torch twin is
// tools/train/plants.py DoubleIntegrator.
class DoubleIntegrator : public Plant {
 public:
  static constexpr double kDt = 0.1;

  const PlantInfo& info() const override;
  std::vector<double> state_from_observation(const std::vector<double>& obs) const override;
  LinearQuadratic linearization() const override;

 protected:
  std::vector<double> observe(const std::vector<double>& state) const override;
  double cost(const std::vector<double>& state, const std::vector<double>& action) const override;
  std::vector<double> next_state(const std::vector<double>& state,
                                 const std::vector<double>& action) const override;
};

// Lane keeping: the kinematic bicycle's lateral motion on a straight lane at a fixed speed
// V = 10 m/s, wheelbase Lw = 2.7 m, dt = 0.05 s. State (e_y [m] lateral offset, e_psi [rad]
// heading error), steering angle delta = 0.1 rad * clamp(u):
//   e_y' = e_y + dt V sin(e_psi),   e_psi' = e_psi + dt (V / Lw) tan(delta),
//   stage cost e_y^2 + 1.0 e_psi^2 + 0.01 u^2 (u clamped, e_psi in rad).
// Observed as (e_y [m], e_psi [deg]): a lane camera reports degrees, and a noise amplitude then
// means something per component. Initial e_y in [-1, 1] m, e_psi in [-0.05, 0.05] rad. The torch
// twin is tools/train/plants.py LaneKeeping.
class LaneKeeping : public Plant {
 public:
  static constexpr double kDt = 0.05;
  static constexpr double kSpeed = 10.0;     // m/s
  static constexpr double kWheelbase = 2.7;  // m
  static constexpr double kMaxSteer = 0.1;   // rad at u = 1
  static constexpr double kPi = 3.14159265358979323846;
  static constexpr double kDegreesPerRadian = 180.0 / kPi;

  const PlantInfo& info() const override;
  std::vector<double> state_from_observation(const std::vector<double>& obs) const override;
  LinearQuadratic linearization() const override;

 protected:
  std::vector<double> observe(const std::vector<double>& state) const override;
  double cost(const std::vector<double>& state, const std::vector<double>& action) const override;
  std::vector<double> next_state(const std::vector<double>& state,
                                 const std::vector<double>& action) const override;
};

// The plants --plant can name.
// "double-integrator", "lane-keeping".
std::vector<std::string> plant_names();

// Throws ToolError naming the flag, the value and the known plants.
std::unique_ptr<Plant> make_plant(const std::string& name);

}  // namespace flipnet::tools::sim

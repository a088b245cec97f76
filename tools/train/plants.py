"""The plants of tools/sim in torch, differentiable, batched: the twins the training optimises through.

The C++ classes in tools/sim/ are the reference; docs/simulation.md gives the equations. A test
(tests/sim) proves both agree along a trajectory (fixture written by `make_twin_fixture` below):

    /usr/bin/python3 tools/train/plants.py   # rewrites tests/sim/fixtures/plant_twins.json
"""

import json
import math
from pathlib import Path

import torch


class DoubleIntegrator:
    """State (p [m], v [m/s]); a = clamp(u) [m/s^2]; explicit Euler, dt 0.1 s."""

    name = "double-integrator"
    dt = 0.1
    observation_names = ["position_m", "velocity_m_per_s"]
    initial_low = [-2.0, -1.0]
    initial_high = [2.0, 1.0]

    def observe(self, state):
        return state

    def stage_cost(self, state, u):
        a = u[:, 0].clamp(-1.0, 1.0)
        return state[:, 0] ** 2 + 0.1 * state[:, 1] ** 2 + 0.01 * a ** 2

    def advance(self, state, u):
        a = u[:, 0].clamp(-1.0, 1.0)
        p, v = state[:, 0], state[:, 1]
        return torch.stack([p + self.dt * v, v + self.dt * a], dim=1)


class LaneKeeping:
    """Kinematic bicycle on a straight lane at 10 m/s: state (e_y [m], e_psi [rad]),
    steering 0.1 rad * clamp(u), dt 0.05 s; the heading is observed in degrees."""

    name = "lane-keeping"
    dt = 0.05
    speed = 10.0
    wheelbase = 2.7
    max_steer = 0.1
    observation_names = ["lateral_offset_m", "heading_error_deg"]
    initial_low = [-1.0, -0.05]
    initial_high = [1.0, 0.05]

    def observe(self, state):
        return torch.stack([state[:, 0], state[:, 1] * (180.0 / math.pi)], dim=1)

    def stage_cost(self, state, u):
        c = u[:, 0].clamp(-1.0, 1.0)
        return state[:, 0] ** 2 + 1.0 * state[:, 1] ** 2 + 0.01 * c ** 2

    def advance(self, state, u):
        delta = self.max_steer * u[:, 0].clamp(-1.0, 1.0)
        e_y, e_psi = state[:, 0], state[:, 1]
        return torch.stack([e_y + self.dt * self.speed * torch.sin(e_psi),
                            e_psi + self.dt * (self.speed / self.wheelbase) * torch.tan(delta)], dim=1)


PLANTS = {p.name: p for p in (DoubleIntegrator(), LaneKeeping())}


def sample_initial_states(plant, batch, generator, dtype=torch.float32):
    low = torch.tensor(plant.initial_low, dtype=dtype)
    high = torch.tensor(plant.initial_high, dtype=dtype)
    return low + (high - low) * torch.rand(batch, len(low), generator=generator, dtype=dtype)


def make_twin_fixture(path):
    """A trajectory per plant in float64: actions sweep past +-1 so the clamp is exercised."""
    out = {}
    initial = {"double-integrator": [1.5, -0.5], "lane-keeping": [0.8, -0.03]}
    for name, plant in PLANTS.items():
        state = torch.tensor([initial[name]], dtype=torch.float64)
        record = {"initial_state": initial[name], "actions": [], "observations": [],
                  "stage_costs": [], "states": []}
        for t in range(120):
            u = torch.tensor([[1.6 * math.sin(0.11 * t) - 0.3 * math.cos(0.37 * t)]], dtype=torch.float64)
            record["actions"].append(u[0].tolist())
            record["observations"].append(plant.observe(state)[0].tolist())
            record["stage_costs"].append(plant.stage_cost(state, u)[0].item())
            state = plant.advance(state, u)
            record["states"].append(state[0].tolist())
        out[name] = record
    Path(path).write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    root = Path(__file__).resolve().parents[2]
    make_twin_fixture(root / "tests" / "sim" / "fixtures" / "plant_twins.json")

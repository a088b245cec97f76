#!/usr/bin/env python3
"""Trains the shipped double-integrator FlipNet and records a closed-loop observation stream.

Run from the repository root with Debian's PyTorch (never needed to build, test or run):

    /usr/bin/python3 tools/train/train_double_integrator.py

Plant: position p and velocity v, p' = p + dt v, v' = v + dt a, dt = 0.1 s, acceleration a in
[-1, 1] (the network's tanh output). Cost per step: p^2 + 0.1 v^2 + 0.01 a^2. Observations carry
uniform noise of amplitude 0.05. The policy is optimised directly through the differentiable
dynamics (backpropagation through 60-step rollouts), with FlipNet's regularisers: lambda_k times
the Frobenius norm of the MLP's Jacobian and lambda_t times the squared filter kernel.

Writes models/double-integrator/: flipnet.pt (state_dict), observations.csv (one noisy closed-loop
run), expected_actions.csv (PyTorch's float64 actions for exactly that stream), train-settings.json
and train.log.
"""

import json
import sys
import time
from pathlib import Path

import torch
from functorch import jacrev, vmap  # torch 1.13 ships functorch separately

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "train"))
from flipnet_torch import ACTS, FlipNet  # noqa: E402

SETTINGS = {
    "seed": 20261213,
    "dt": 0.1,
    "obs_len": 8,
    "hidden": [64, 64],
    "activation": "gelu",
    "noise_amplitude": 0.05,
    "window_order": "oldest-first",
    "window_pad": "first",
    "iterations": 400,
    "batch": 256,
    "horizon": 60,
    "learning_rate": 3e-3,
    "lambda_k": 1e-3,
    "lambda_t": 1e-4,
    "record_steps": 300,
    "record_initial_state": [1.5, -0.5],
}
OUT = ROOT / "models" / "double-integrator"


def step_plant(state, action, dt):
    p, v = state[:, 0], state[:, 1]
    a = action[:, 0]
    return torch.stack([p + dt * v, v + dt * a], dim=1)


def stage_cost(state, action):
    return state[:, 0] ** 2 + 0.1 * state[:, 1] ** 2 + 0.01 * action[:, 0] ** 2


def window_of(history, obs_len):
    """history: list of (B, D) network inputs, oldest first; padded with the first one."""
    rows = history[-obs_len:]
    rows = [history[0]] * (obs_len - len(rows)) + rows
    return torch.stack(rows, dim=1)  # (B, L, D), oldest first


def rollout(net, state, noise, generator, horizon):
    history, total = [], 0.0
    for _ in range(horizon):
        obs = state + noise * (2 * torch.rand(state.shape, generator=generator) - 1)
        history.append(obs)
        action = net(window_of(history, net.obs_len))
        total = total + stage_cost(state, action).mean()
        state = step_plant(state, action, SETTINGS["dt"])
    return total / horizon, history


def jacobian_penalty(net, features):
    jac = vmap(jacrev(lambda x: net.mlp(x)))(features)  # (B, A, D)
    return jac.flatten(1).norm(dim=1).mean()


def main():
    s = SETTINGS
    torch.manual_seed(s["seed"])
    torch.set_num_threads(2)
    generator = torch.Generator().manual_seed(s["seed"])
    net = FlipNet([2] + s["hidden"] + [1], obs_dim=2, obs_len=s["obs_len"], act=ACTS[s["activation"]])
    with torch.no_grad():
        net.filter_kernel[..., 0] = 1.0  # start at the identity filter, as the public init
    optimiser = torch.optim.Adam(net.parameters(), lr=s["learning_rate"])
    log = []
    start = time.time()
    for it in range(s["iterations"]):
        state = torch.stack([4 * torch.rand(s["batch"], generator=generator) - 2,
                             2 * torch.rand(s["batch"], generator=generator) - 1], dim=1)
        cost, history = rollout(net, state, s["noise_amplitude"], generator, s["horizon"])
        feats = net.filt(window_of(history, s["obs_len"]))[:, 0, :]
        loss = (cost + s["lambda_k"] * jacobian_penalty(net, feats)
                + s["lambda_t"] * net.filter_kernel.pow(2).sum())
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        if it % 25 == 0 or it == s["iterations"] - 1:
            line = f"iteration {it:4d}  cost {cost.item():.5f}  loss {loss.item():.5f}  t {time.time() - start:.0f}s"
            print(line, flush=True)
            log.append(line)

    net.eval()
    OUT.mkdir(parents=True, exist_ok=True)
    torch.save(net.state_dict(), OUT / "flipnet.pt")
    record(net.double(), OUT)
    (OUT / "train-settings.json").write_text(json.dumps(s, indent=2) + "\n")
    (OUT / "train.log").write_text("\n".join(log) + "\n")


def record(net, out):
    """One closed-loop run; observations rounded to float32 exactly as written."""
    s = SETTINGS
    generator = torch.Generator().manual_seed(s["seed"] + 1)
    state = torch.tensor([s["record_initial_state"]], dtype=torch.float64)
    history, obs_rows, act_rows = [], [], []
    with torch.no_grad():
        for _ in range(s["record_steps"]):
            noise = s["noise_amplitude"] * (2 * torch.rand(state.shape, generator=generator, dtype=torch.float64) - 1)
            obs = (state + noise).float().double()
            history.append(obs)
            action = net(window_of(history, s["obs_len"]))
            obs_rows.append(",".join("%.9g" % x for x in obs[0].float().tolist()))
            act_rows.append(",".join("%.17g" % x for x in action[0].tolist()))
            state = step_plant(state, action, s["dt"])
    (out / "observations.csv").write_text("# position_m,velocity_m_per_s\n" + "\n".join(obs_rows) + "\n")
    (out / "expected_actions.csv").write_text("\n".join(act_rows) + "\n")


if __name__ == "__main__":
    main()

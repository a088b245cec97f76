#!/usr/bin/env python3
"""Trains a shipped reference policy (FlipNet or its MLP baseline) on one plant of tools/sim.

Run from the repository root with Debian's PyTorch (never needed to build, test or run):

    /usr/bin/python3 tools/train/train_policy.py --task double-integrator --net flipnet
    /usr/bin/python3 tools/train/train_policy.py --task lane-keeping --net mlp

Direct policy optimisation: batches of closed-loop rollouts through the differentiable torch twin
of the plant (tools/train/plants.py), with uniform observation noise, minimising the mean stage
cost by backpropagation through time. FlipNet adds its two regularisers: lambda_k times the
Frobenius norm of the MLP's Jacobian at the filtered features, and lambda_t times the squared
filter kernel. The MLP baseline has the same hidden sizes, activations and training, without them.

Writes models/<task>/: <net>.pt (torch.save of the state_dict; FlipNet with the public FlipNet.py
names, the MLP as an nn.Sequential 0/2/4), <net>-observations.csv (one noisy closed-loop run) and
<net>-expected-actions.csv (PyTorch's float64 actions for exactly that stream), and the settings and
log as <net>-train.json / <net>-train.log. Exporting to a blob is flipnet-export's job (the README
of the folder gives the command).
"""

import argparse
import json
import sys
import time
from pathlib import Path

import torch
from functorch import jacrev, vmap  # torch 1.13 ships functorch separately

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "train"))
from flipnet_torch import ACTS, FlipNet, mlp  # noqa: E402
from plants import PLANTS, sample_initial_states  # noqa: E402

COMMON = {
    "hidden": [64, 64],
    "activation": "gelu",
    "output_activation": "tanh",
    "window_order": "newest-first",  # row 0 is the newest observation: the identity kernel is no lag
    "window_pad": "first",
    "batch": 256,
    "learning_rate": 3e-3,
    "kernel_learning_rate": 3e-2,
    "record_steps": 300,
}
TASKS = {
    "double-integrator": {
        "seed": 20261213, "obs_len": 16, "train_noise_amplitude": 0.1, "iterations": 400,
        "horizon": 80, "lambda_k": 1e-2, "lambda_t": 1e-2, "record_initial_state": [1.5, -0.5],
    },
    "lane-keeping": {
        "seed": 20261214, "obs_len": 16, "train_noise_amplitude": 0.1, "iterations": 400,
        "horizon": 100, "lambda_k": 1e-3, "lambda_t": 3e-3, "record_initial_state": [0.8, -0.03],
    },
}


def window_of(history, obs_len):
    """history: list of (B, D) observations, oldest first -> (B, L, D) newest first, padded with
    the first observation (the runtime's newest-first / pad-first window)."""
    rows = history[-obs_len:][::-1]
    rows = rows + [history[0]] * (obs_len - len(rows))
    return torch.stack(rows, dim=1)


class Closed:
    """A network behind the runtime's interface: the observation history in, the action out."""

    def __init__(self, net, kind, obs_len):
        self.net, self.kind, self.obs_len = net, kind, obs_len

    def __call__(self, history):
        if self.kind == "flipnet":
            return self.net(window_of(history, self.obs_len))
        return self.net(history[-1])


def rollout(policy, plant, state, amplitude, generator, horizon, keep_features_every=0):
    history, total, actions = [], 0.0, []
    for _ in range(horizon):
        obs = plant.observe(state)
        obs = obs + amplitude * (2 * torch.rand(obs.shape, generator=generator, dtype=obs.dtype) - 1)
        history.append(obs)
        action = policy(history)
        actions.append(action)
        total = total + plant.stage_cost(state, action).mean()
        state = plant.advance(state, action)
    return total / horizon, history, actions


def jacobian_penalty(net, features):
    jac = vmap(jacrev(lambda x: net.mlp(x)))(features)  # (B, A, D)
    return jac.flatten(1).norm(dim=1).mean()


def evaluate(policy, plant, amplitude, runs=64, steps=200, seed=7):
    """Diagnostics only (the shipped figures come from flipnet-sim): cost and action fluctuation."""
    generator = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        state = sample_initial_states(plant, runs, generator)
        cost, _, actions = rollout(policy, plant, state, amplitude, generator, steps)
        a = torch.stack(actions, dim=1).clamp(-1, 1)  # (B, T, A)
        fluctuation = (a[:, 1:] - a[:, :-1]).abs().mean()
    return cost.item(), fluctuation.item()


def build(kind, s, obs_dim):
    sizes = [obs_dim] + s["hidden"] + [1]
    act, out_act = ACTS[s["activation"]], ACTS[s["output_activation"]]
    if kind == "mlp":
        return mlp(sizes, act, out_act)
    net = FlipNet(sizes, obs_dim=obs_dim, obs_len=s["obs_len"], act=act, out_act=out_act)
    with torch.no_grad():
        net.filter_kernel[..., 0] = 1.0  # the identity filter, as the public initialisation
    return net


def train(kind, task, s, log):
    plant = PLANTS[task]
    torch.manual_seed(s["seed"])
    generator = torch.Generator().manual_seed(s["seed"])
    obs_dim = len(plant.observation_names)
    net = build(kind, s, obs_dim)
    policy = Closed(net, kind, s["obs_len"])
    # The kernel gets its own, larger step: Adam moves each weight by about the learning rate per
    # iteration, and the kernel has far to go from the identity to a low-pass filter.
    groups = [{"params": list((net.mlp if kind == "flipnet" else net).parameters())}]
    if kind == "flipnet":
        groups.append({"params": [net.filter_kernel], "lr": s["kernel_learning_rate"]})
    optimiser = torch.optim.Adam(groups, lr=s["learning_rate"])
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, s["iterations"])
    start = time.time()
    for it in range(s["iterations"]):
        state = sample_initial_states(plant, s["batch"], generator)
        cost, history, _ = rollout(policy, plant, state, s["train_noise_amplitude"], generator,
                                   s["horizon"])
        loss = cost
        if kind == "flipnet":
            picks = range(s["obs_len"], s["horizon"], 8)
            feats = torch.cat([net.filt(window_of(history[: t + 1], s["obs_len"]))[:, 0, :]
                               for t in picks])
            loss = (loss + s["lambda_k"] * jacobian_penalty(net, feats)
                    + s["lambda_t"] * net.filter_kernel.pow(2).sum())
        optimiser.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(net.parameters(), 10.0)
        optimiser.step()
        schedule.step()
        if it % 50 == 0 or it == s["iterations"] - 1:
            log(f"iteration {it:4d}  cost {cost.item():.5f}  loss {loss.item():.5f}  "
                f"t {time.time() - start:.0f}s")
    net.eval()
    for amplitude in (0.0, 0.1, 0.2):
        c, f = evaluate(policy, plant, amplitude)
        log(f"evaluation noise {amplitude:.2f}: cost {c:.5f}  action fluctuation {f:.5f}")
    return net, policy


def record(policy, plant, s, out, kind):
    """One closed-loop run in float64; observations rounded to float32 exactly as written."""
    generator = torch.Generator().manual_seed(s["seed"] + 1)
    state = torch.tensor([s["record_initial_state"]], dtype=torch.float64)
    history, obs_rows, act_rows = [], [], []
    amplitude = s["train_noise_amplitude"]
    with torch.no_grad():
        for _ in range(s["record_steps"]):
            obs = plant.observe(state)
            obs = obs + amplitude * (2 * torch.rand(obs.shape, generator=generator, dtype=torch.float64) - 1)
            obs = obs.float().double()
            history.append(obs)
            action = policy(history)
            obs_rows.append(",".join("%.9g" % x for x in obs[0].float().tolist()))
            act_rows.append(",".join("%.17g" % x for x in action[0].tolist()))
            state = plant.advance(state, action)
    header = "# " + ",".join(plant.observation_names) + "\n"
    (out / f"{kind}-observations.csv").write_text(header + "\n".join(obs_rows) + "\n")
    (out / f"{kind}-expected-actions.csv").write_text("\n".join(act_rows) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--task", choices=sorted(TASKS), required=True)
    parser.add_argument("--net", choices=["flipnet", "mlp"], required=True)
    parser.add_argument("--out", type=Path, help="output folder (default models/<task>)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=JSON",
                        help="override a setting, e.g. --set lambda_k=0.01 (for experiments)")
    args = parser.parse_args()
    s = dict(COMMON, **TASKS[args.task], task=args.task, net=args.net)
    for item in args.set:
        key, value = item.split("=", 1)
        if key not in s:
            parser.error(f"--set {key}: no such setting")
        s[key] = json.loads(value)
    torch.set_num_threads(2)
    out = args.out or ROOT / "models" / args.task
    out.mkdir(parents=True, exist_ok=True)
    lines = []

    def log(line):
        print(line, flush=True)
        lines.append(line)

    net, policy = train(args.net, args.task, s, log)
    torch.save(net.state_dict(), out / f"{args.net}.pt")
    record(Closed(net.double(), args.net, s["obs_len"]), PLANTS[args.task], s, out, args.net)
    (out / f"{args.net}-train.json").write_text(json.dumps(s, indent=2) + "\n")
    (out / f"{args.net}-train.log").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

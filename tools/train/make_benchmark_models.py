#!/usr/bin/env python3
"""The three benchmark models of docs/performance.md (issue "Latency profiling and speed").

    /usr/bin/python3 tools/train/make_benchmark_models.py [--build build]

Writes models/benchmark/<name>.pt (torch.save of a FlipNet state_dict with the public FlipNet.py
names), <name>-observations.csv (a seeded stream within the input scale), and
<name>-expected-actions.csv (PyTorch's float64 actions for exactly that stream), then exports each
checkpoint with the flags of models/benchmark/manifest.json to <name>.flip.

The weights are PyTorch's default initialisation from a fixed seed, with a filter kernel near 1:
the models measure speed, not control quality, so they are not trained. Their shapes are the
issue's: FlipNet, 2-D filter, GELU hidden layers, tanh output.
"""

import argparse
import json
import math
import subprocess
import sys
import zlib
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[2]
FOLDER = ROOT / "models" / "benchmark"
sys.path.insert(0, str(Path(__file__).resolve().parent))
from flipnet_torch import FlipNet  # noqa: E402
from train_policy import window_of  # noqa: E402  (newest first, padded with the first row)

MODELS = {
    # name: obs_dim, obs_len, hidden, action_dim
    "small": (10, 10, [256, 256], 2),
    "cheetah": (17, 16, [256, 256], 6),
    "humanoid": (348, 8, [256, 256], 17),
}
STEPS = 64


def build(name, obs_dim, obs_len, hidden, action_dim):
    torch.manual_seed(zlib_seed(name))
    net = FlipNet([obs_dim] + hidden + [action_dim], obs_dim, obs_len, torch.nn.GELU)
    with torch.no_grad():
        kernel = net.filter_kernel
        kernel[..., 0] = 1.0 + 0.1 * torch.randn(kernel.shape[:-1])
        kernel[..., 1] = 0.1 * torch.randn(kernel.shape[:-1])
    return net.eval()


def zlib_seed(name):
    return zlib.crc32(name.encode())


def record(net, name, obs_dim, obs_len):
    """A stream of smooth signals plus noise, rounded to float32 as written; float64 actions."""
    generator = torch.Generator().manual_seed(zlib_seed(name) + 1)
    phase = 2 * math.pi * torch.rand(obs_dim, generator=generator, dtype=torch.float64)
    rate = 0.05 + 0.3 * torch.rand(obs_dim, generator=generator, dtype=torch.float64)
    reference = net.double()
    history, obs_rows, act_rows = [], [], []
    with torch.no_grad():
        for t in range(STEPS):
            noise = 0.2 * (2 * torch.rand(obs_dim, generator=generator, dtype=torch.float64) - 1)
            obs = (0.8 * torch.sin(rate * t + phase) + noise).float().double().unsqueeze(0)
            history.append(obs)
            action = reference(window_of(history, obs_len))
            obs_rows.append(",".join("%.9g" % x for x in obs[0].float().tolist()))
            act_rows.append(",".join("%.17g" % x for x in action[0].tolist()))
    header = "# " + ",".join(f"x{i}" for i in range(obs_dim)) + "\n"
    (FOLDER / f"{name}-observations.csv").write_text(header + "\n".join(obs_rows) + "\n")
    (FOLDER / f"{name}-expected-actions.csv").write_text("\n".join(act_rows) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", type=Path, default=ROOT / "build")
    args = parser.parse_args()
    torch.set_num_threads(1)
    FOLDER.mkdir(parents=True, exist_ok=True)
    manifest = json.loads((FOLDER / "manifest.json").read_text())
    exporter = args.build / "tools" / "export" / "flipnet-export"
    for entry in manifest:
        name = entry["net"]
        obs_dim, obs_len, hidden, action_dim = MODELS[name]
        net = build(name, obs_dim, obs_len, hidden, action_dim)
        torch.save(net.float().state_dict(), FOLDER / f"{name}.pt")
        record(net, name, obs_dim, obs_len)
        command = [str(exporter), f"models/benchmark/{name}.pt", "-o",
                   f"models/benchmark/{name}.flip", "--force"] + entry["export_args"]
        print("+", " ".join(command[1:]), flush=True)
        subprocess.run(command, cwd=ROOT, check=True)


if __name__ == "__main__":
    main()

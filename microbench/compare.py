#!/usr/bin/python3
"""Times the benchmark models three ways, side by side, on this machine in one run.

    /usr/bin/python3 microbench/compare.py [--models small,cheetah,humanoid] [--steps 10000]
        [--warmup 1000] [--rounds 5] [--build build] [--json OUT]

1. PyTorch eager (python3-torch): the FlipNet module of tools/train/flipnet_torch.py with
   models/benchmark/<name>.pt, batch 1, one thread, no_grad, called on a ready (1, L, D) window.
   The same step with the window built by train_policy.window_of is reported beside it.
2. LibTorch C++ (libtorch-dev): that module traced to TorchScript, timed call by call by
   microbench/libtorch/libtorch_step (built here, into --libtorch-build), one thread, InferenceMode.
3. The runtime: flipnet-latency on models/benchmark/<name>.flip over the recorded observations.
   Its step includes taking the new observation into the window; the Torch figures do not.

First the three must give the same action (to 1e-4) on the same window: the last one of the
recorded stream, with flipnet-replay giving the runtime's. Then every round times each model
three ways, in an order that rotates from round to round, so load drift on a shared machine
hits all three alike; a quantile's figure is its median over the rounds.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools" / "train"))
from flipnet_torch import FlipNet  # noqa: E402
from train_policy import window_of  # noqa: E402  (newest first, padded with the first row)

KEYS = ("p50_us", "p99_us", "p999_us", "max_us", "mean_us")
TOLERANCE = 1e-4


def run(command):
    command = [str(c) for c in command]
    done = subprocess.run(command, text=True, capture_output=True)
    if done.returncode != 0:
        sys.exit(f"compare.py: {' '.join(command)} failed ({done.returncode}):\n{done.stderr}")
    return done


def read_rows(path):
    rows = []
    for line in Path(path).read_text().splitlines():
        if line and not line.startswith("#"):
            rows.append([float(v) for v in line.split(",")])
    return rows


def quantiles(ns):
    """Nearest-rank quantiles in microseconds, as libtorch_step computes them."""
    ns = sorted(ns)

    def at(q):
        rank = max(1, math.ceil(q * len(ns) - 1e-9))
        return ns[min(rank, len(ns)) - 1] / 1e3

    return {"p50_us": at(0.5), "p99_us": at(0.99), "p999_us": at(0.999),
            "max_us": ns[-1] / 1e3, "mean_us": sum(ns) / len(ns) / 1e3, "steps": len(ns)}


class Model:
    """One benchmark model: its PyTorch module, recorded stream and the last window of it."""

    def __init__(self, name, workdir):
        self.name = name
        self.blob = ROOT / "models" / "benchmark" / f"{name}.flip"
        self.observations = ROOT / "models" / "benchmark" / f"{name}-observations.csv"
        state = torch.load(ROOT / "models" / "benchmark" / f"{name}.pt")
        weights = [state[k] for k in sorted((k for k in state if k.endswith(".weight")),
                                            key=lambda k: int(k.split(".")[1]))]
        sizes = [weights[0].shape[1]] + [w.shape[0] for w in weights]
        self.obs_dim, self.obs_len = sizes[0], state["filter_kernel"].shape[0]
        self.net = FlipNet(sizes, self.obs_dim, self.obs_len, torch.nn.GELU)
        self.net.load_state_dict(state)
        self.net.eval()
        self.history = [torch.tensor([row]) for row in read_rows(self.observations)]
        self.window = window_of(self.history, self.obs_len)
        self.script = workdir / f"{name}.torchscript.pt"
        self.window_file = workdir / f"{name}-window.txt"
        with torch.no_grad():
            torch.jit.trace(self.net, self.window).save(str(self.script))
        self.window_file.write_text(
            "\n".join(" ".join("%.9g" % v for v in row) for row in self.window[0].tolist()) + "\n")

    def eager_action(self):
        with torch.no_grad():
            return self.net(self.window)[0].tolist()

    def time_eager(self, steps, warmup):
        """Forward on the ready window; then the same with window_of inside the timed step."""
        with torch.no_grad():
            for _ in range(warmup):
                self.net(self.window)
            ns = []
            for _ in range(steps):
                start = time.perf_counter_ns()
                self.net(self.window)
                ns.append(time.perf_counter_ns() - start)
            history, rows, ns_window = self.history[-self.obs_len:], self.history, []
            for i in range(steps):
                start = time.perf_counter_ns()
                history = history[1:] + [rows[i % len(rows)]]
                self.net(window_of(history, self.obs_len))
                ns_window.append(time.perf_counter_ns() - start)
        result = quantiles(ns)
        result["p50_with_window_us"] = quantiles(ns_window)["p50_us"]
        return result


def libtorch_run(program, model, steps, warmup):
    out = run([program, model.script, model.window_file, "--obs-len", model.obs_len,
               "--obs-dim", model.obs_dim, "--steps", steps, "--warmup", warmup]).stdout
    return json.loads(out)


def runtime_run(latency, model, steps, warmup, workdir, tag):
    report = workdir / f"{model.name}-{tag}.json"
    run([latency, model.blob, "--steps", steps, "--warmup", warmup, "--input",
         model.observations, "--json", report, "--quiet"])
    data = json.loads(report.read_text())
    return {k: data[k] for k in KEYS + ("steps", "page_faults")}


def runtime_action(replay, model, workdir):
    actions = workdir / f"{model.name}-actions.csv"
    run([replay, model.blob, "--input", model.observations, "--output", actions])
    return read_rows(actions)[-1]


def worst_difference(a, b):
    return max(abs(x - y) / max(1.0, abs(y)) for x, y in zip(a, b))


def build_libtorch(build_dir):
    run(["cmake", "-S", ROOT / "microbench" / "libtorch", "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release"])
    run(["cmake", "--build", build_dir, "-j2"])
    return build_dir / "libtorch_step"


def check_agreement(model, replay, libtorch, workdir):
    runtime = runtime_action(replay, model, workdir)
    eager = model.eager_action()
    scripted = libtorch_run(libtorch, model, 1, 0)["action"]
    worst = max(worst_difference(eager, runtime), worst_difference(scripted, runtime))
    print(f"{model.name}: the three actions agree to {worst:.2g} "
          f"(runtime: {' '.join('%.6f' % v for v in runtime)})")
    if not (worst <= TOLERANCE and len(eager) == len(runtime) == len(scripted)):
        sys.exit(f"compare.py: {model.name}: PyTorch, LibTorch and the runtime disagree "
                 f"by {worst:.3g} (limit {TOLERANCE}); not timing different computations")
    return worst


def print_table(name, figures):
    eager, libtorch, runtime = figures["pytorch_eager"], figures["libtorch"], figures["runtime"]
    print(f"\n{name}   (us per step, medians over rounds)")
    print(f"{'':16}{'p50':>10}{'p99':>10}{'p99.9':>10}{'max':>10}")
    for label, f in (("PyTorch eager", eager), ("LibTorch", libtorch), ("flipnet-rt", runtime)):
        print(f"{label:16}" + "".join(f"{f[k]:10.2f}" for k in ("p50_us", "p99_us", "p999_us",
                                                                 "max_us")))
    print(f"ratios of p50: LibTorch/runtime {figures['libtorch_over_runtime']:.1f}x, "
          f"PyTorch/runtime {figures['pytorch_over_runtime']:.1f}x "
          f"(within a round, median: {figures['libtorch_over_runtime_per_round']:.1f}x, "
          f"{figures['pytorch_over_runtime_per_round']:.1f}x)")
    print(f"eager with window_of p50 {eager['p50_with_window_us']:.2f} us; "
          f"runtime page faults {runtime['page_faults']:.0f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--models", default="small,cheetah,humanoid")
    parser.add_argument("--steps", type=int, default=10000, help="timed steps per way and round")
    parser.add_argument("--warmup", type=int, default=1000)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--build", type=Path, default=ROOT / "build",
                        help="flipnet-rt build with tools/latency and tools/replay")
    parser.add_argument("--libtorch-build", type=Path, default=ROOT / "build-libtorch")
    parser.add_argument("--cpu", type=int, help="pin this script and the programs it runs to CPU K")
    parser.add_argument("--json", type=Path, help="write every figure here")
    args = parser.parse_args()
    if args.cpu is not None:
        os.sched_setaffinity(0, {args.cpu})  # inherited by libtorch_step and flipnet-latency
    latency = args.build / "tools" / "latency" / "flipnet-latency"
    replay = args.build / "tools" / "replay" / "flipnet-replay"
    for tool in (latency, replay):
        if not tool.exists():
            sys.exit(f"compare.py: {tool} not found: build flipnet-rt first (--build DIR)")
    torch.set_num_threads(1)
    libtorch = build_libtorch(args.libtorch_build.resolve())

    with tempfile.TemporaryDirectory(prefix="flipnet-compare-") as tmp:
        workdir = Path(tmp)
        models = [Model(name, workdir) for name in args.models.split(",")]
        agreement = {m.name: check_agreement(m, replay, libtorch, workdir) for m in models}
        ways = {
            "pytorch_eager": lambda m, r: m.time_eager(args.steps, args.warmup),
            "libtorch": lambda m, r: libtorch_run(libtorch, m, args.steps, args.warmup),
            "runtime": lambda m, r: runtime_run(latency, m, args.steps, args.warmup, workdir, r),
        }
        order = list(ways)
        samples = {m.name: {w: [] for w in ways} for m in models}
        for r in range(args.rounds):
            rotated = order[r % 3:] + order[:r % 3]
            for m in models:
                for way in rotated:
                    samples[m.name][way].append(ways[way](m, r))
            print(f"round {r + 1}/{args.rounds} done", file=sys.stderr, flush=True)

    report = {"steps": args.steps, "warmup": args.warmup, "rounds": args.rounds,
              "torch_version": torch.__version__, "models": {}}
    for m in models:
        figures = {}
        for way, runs in samples[m.name].items():
            figures[way] = {k: statistics.median(run[k] for run in runs)
                            for k in runs[0] if k != "action" and k != "torch_version"}
        runs = samples[m.name]
        for way, key in (("libtorch", "libtorch_over_runtime"),
                         ("pytorch_eager", "pytorch_over_runtime")):
            figures[key] = figures[way]["p50_us"] / figures["runtime"]["p50_us"]
            # The same ratio taken within each round, where load drift hits both alike.
            figures[key + "_per_round"] = statistics.median(
                a["p50_us"] / b["p50_us"] for a, b in zip(runs[way], runs["runtime"]))
        figures["action_agreement"] = agreement[m.name]
        figures["rounds"] = samples[m.name]
        report["models"][m.name] = figures
        print_table(m.name, figures)
    if args.json:
        args.json.write_text(json.dumps(report, indent=2) + "\n")
        print(f"\nwrote {args.json}")


if __name__ == "__main__":
    main()

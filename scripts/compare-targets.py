#!/usr/bin/env python3
"""Replays every shipped model (models/manifest.json, models/benchmark/manifest.json) with the
host's flipnet-replay and with each cross build's under its emulator, and prints, per model and
target, how far the target's actions are from the host's and from PyTorch's (docs/targets.md).

  scripts/compare-targets.py --host build --target aarch64=build-aarch64 --target armhf=build-armhf

Standard library only. Each target build's emulator command is read from its
target-emulator.txt (cmake/target_runner.cmake).
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def emulator_of(build):
    # cmake/target_runner.cmake writes the emulator's command there (empty in a native build).
    with open(os.path.join(build, "target-emulator.txt")) as f:
        return shlex.split(f.read())


def read_actions(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                rows.append([float(v) for v in line.split(",")])
    return rows


def worst_relative_error(got, expected):
    return max(abs(a - e) / max(1.0, abs(e)) for ra, re in zip(got, expected) for a, e in zip(ra, re))


def replay(command, blob, observations, output):
    subprocess.run(command + [blob, "-i", observations, "-o", output, "--force", "--quiet"],
                   check=True)
    return read_actions(output)


def models():
    for manifest in ("models/manifest.json", "models/benchmark/manifest.json"):
        with open(os.path.join(ROOT, manifest)) as f:
            for entry in json.load(f):
                yield entry["task"], entry["net"], os.path.join(ROOT, "models", entry["task"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--host", required=True, help="host build folder")
    parser.add_argument("--target", action="append", required=True, metavar="NAME=BUILD")
    args = parser.parse_args()
    host_replay = [os.path.join(args.host, "tools", "replay", "flipnet-replay")]
    targets = []
    for spec in args.target:
        name, build = spec.split("=", 1)
        emulator = emulator_of(build)
        if not emulator:
            sys.exit("compare-targets: %s is not a cross build with an emulator" % build)
        targets.append((name, emulator + [os.path.join(build, "tools", "replay", "flipnet-replay")]))
    print("| model | steps | target | max abs diff from host | bit-equal to host "
          "| worst rel. error vs PyTorch (host) |")
    print("|---|---:|---|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as work:
        for task, net, folder in models():
            blob = os.path.join(folder, net + ".flip")
            observations = os.path.join(folder, net + "-observations.csv")
            expected = read_actions(os.path.join(folder, net + "-expected-actions.csv"))
            host = replay(host_replay, blob, observations, os.path.join(work, "host.csv"))
            host_error = worst_relative_error(host, expected)
            for name, command in targets:
                got = replay(command, blob, observations, os.path.join(work, name + ".csv"))
                if len(got) != len(host):
                    sys.exit("compare-targets: %s gave %d rows for %s/%s, host %d"
                             % (name, len(got), task, net, len(host)))
                diffs = [abs(a - h) for ra, rh in zip(got, host) for a, h in zip(ra, rh)]
                error = worst_relative_error(got, expected)
                equal = sum(1 for d in diffs if d == 0.0) / len(diffs)
                print("| %s/%s | %d | %s | %.2g | %.1f %% | %.2g (%.2g) |"
                      % (task, net, len(host), name, max(diffs), 100 * equal, error, host_error))
    return 0


if __name__ == "__main__":
    sys.exit(main())

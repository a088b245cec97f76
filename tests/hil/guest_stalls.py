#!/usr/bin/python3
"""Runs a command and stalls the User-Mode Linux guests it starts, as a shared host does: the
whole guest stops for a random while, again and again (docs/can-bench.md, "Guest stalls").

  guest_stalls.py [--seed S] [--min-ms 20] [--max-ms 1500] [--gap-s 0.5,4] -- COMMAND ARGS...

e.g. tests/hil/guest_stalls.py -- ctest --test-dir build -L hil --output-on-failure

A guest is stalled by SIGSTOP to its kernel's host processes (the UML processes under COMMAND
that no one traces; the guest's own processes are its ptrace tracees and stop at their next
trap) and resumed by SIGCONT; the guest's clock runs on meanwhile, so its timers fire late on
resumption, as after the hypervisor's steal. Only processes under COMMAND are touched. Each stall
is printed to stderr with its length. Exits with COMMAND's status.
"""
import argparse
import os
import random
import signal
import subprocess
import sys
import time


def children_of():
    """Host pid -> child pids, from /proc."""
    tree = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        tree.setdefault(int(fields[1]), []).append(int(entry))
    return tree


def guest_kernels(root):
    """The untraced UML processes under root: the guest kernels' host side."""
    tree, found, todo = children_of(), [], [root]
    while todo:
        pid = todo.pop()
        for child in tree.get(pid, []):
            todo.append(child)
            try:
                with open("/proc/%d/cmdline" % child, "rb") as f:
                    argv0 = f.read().split(b"\0")[0]
                with open("/proc/%d/status" % child) as f:
                    tracer = next(int(l.split()[1]) for l in f if l.startswith("TracerPid:"))
            except (OSError, StopIteration):
                continue
            if os.path.basename(argv0).startswith(b"linux") and tracer == 0:
                found.append(child)
    return found


def signal_all(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=int.from_bytes(os.urandom(4), "little"))
    parser.add_argument("--min-ms", type=float, default=20.0)
    parser.add_argument("--max-ms", type=float, default=1500.0)
    parser.add_argument("--gap-s", default="0.5,4", help="between stalls: LOW,HIGH seconds")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command")
    low, high = (float(x) for x in args.gap_s.split(","))
    rng = random.Random(args.seed)
    print("guest_stalls: seed %d, stalls of %.0f-%.0f ms every %.1f-%.1f s"
          % (args.seed, args.min_ms, args.max_ms, low, high), file=sys.stderr, flush=True)
    child = subprocess.Popen(command)
    stalls, worst = 0, 0.0
    try:
        while child.poll() is None:
            time.sleep(rng.uniform(low, high))
            # Log-uniform: mostly tens of ms, now and then over a second, as seen on this host.
            ms = args.min_ms * (args.max_ms / args.min_ms) ** rng.random()
            pids = guest_kernels(child.pid)
            if not pids:
                continue
            signal_all(pids, signal.SIGSTOP)
            time.sleep(ms / 1000)
            signal_all(pids, signal.SIGCONT)
            stalls, worst = stalls + 1, max(worst, ms)
            print("guest_stalls: %.0f ms (pids %s)" % (ms, " ".join(map(str, pids))),
                  file=sys.stderr, flush=True)
    finally:
        if child.poll() is None:
            child.wait()
    print("guest_stalls: %d stalls, the longest %.0f ms" % (stalls, worst), file=sys.stderr,
          flush=True)
    return child.returncode


if __name__ == "__main__":
    sys.exit(main())

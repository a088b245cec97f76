#!/usr/bin/python3
"""Runs one tool on one generated input under a time and memory budget, and checks the outcome.

    bounded_run.py --work DIR --generator SCRIPT --case NAME --input FILE
                   (--expect-error REGEX | --expect-success) [--output FILE]...
                   [--seconds 20] [--memory-mib 1024] [--no-address-limit] -- COMMAND...

`python3 SCRIPT NAME DIR/FILE` makes the input first (its time is not counted); then COMMAND, with
@INPUT@ and @WORK@ replaced, runs with its address space capped at --memory-mib (RLIMIT_AS) and is
killed after --seconds of wall time. The test fails if the command overruns either budget, ends
with the wrong status, prints a stderr that does not match, or changes anything in DIR but the
--output files it was asked to write (a failing run may write none of them). It prints the wall
time and the peak resident size, so each budget's margin is in the test log.

--no-address-limit is for sanitizer builds, whose shadow memory needs terabytes of address space:
there the peak resident size is checked against the budget instead.
"""
import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile
import time


def snapshot(folder):
    """Every path under `folder` with its size and modification time, symlinks not followed."""
    seen = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            path = os.path.join(root, name)
            info = os.lstat(path)
            seen[path] = (info.st_mode, info.st_size, info.st_mtime_ns)
    return seen


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", required=True)
    parser.add_argument("--generator", required=True)
    parser.add_argument("--case", required=True)
    parser.add_argument("--input", required=True)
    outcome = parser.add_mutually_exclusive_group(required=True)
    outcome.add_argument("--expect-error")
    outcome.add_argument("--expect-success", action="store_true")
    parser.add_argument("--output", action="append", default=[])
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--memory-mib", type=int, default=1024)
    parser.add_argument("--no-address-limit", action="store_true")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if not command:
        parser.error("no command after --")

    work = os.path.abspath(args.work)
    subprocess.run(["rm", "-rf", work], check=True)
    os.makedirs(work)
    input_path = os.path.join(work, args.input)
    subprocess.run([sys.executable, args.generator, args.case, input_path], check=True)
    command = [word.replace("@INPUT@", input_path).replace("@WORK@", work) for word in command]
    outputs = {os.path.join(work, name) for name in args.output}
    before = snapshot(work)

    limit = args.memory_mib << 20

    def cap_address_space():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        child = subprocess.Popen(command, stdout=out, stderr=err,
                                 preexec_fn=None if args.no_address_limit else cap_address_space)
        # wait4 gives this child's own peak resident size, not the generator's.
        while True:
            pid, status, usage = os.wait4(child.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() - start > args.seconds:
                child.kill()
                os.wait4(child.pid, 0)
                sys.exit(f"{args.case}: still running after {args.seconds:g} s: {' '.join(command)}")
            time.sleep(0.01)
        seconds = time.monotonic() - start
        err.seek(0)
        stderr = err.read().decode(errors="replace")
    returncode = os.waitstatus_to_exitcode(status)
    peak_mib = usage.ru_maxrss / 1024
    print(f"{args.case}: exit {returncode} in {seconds:.2f} s, peak resident {peak_mib:.0f} MiB "
          f"(budget {args.seconds:g} s, {args.memory_mib} MiB)")
    print(f"stderr: {stderr.strip()[:2000]}")

    failures = []
    if returncode < 0:
        failures.append(f"killed by signal {-returncode}")
    if args.expect_success:
        if returncode != 0:
            failures.append(f"exit status {returncode}, expected 0")
    else:
        if returncode == 0:
            failures.append("exit status 0, expected an error")
        if not re.search(args.expect_error, stderr):
            failures.append(f"stderr does not match '{args.expect_error}'")
        if re.search(r"bad_alloc|terminate called|error: internal:", stderr):
            failures.append("ran out of memory or failed inside instead of refusing up front")
    if args.no_address_limit and peak_mib > args.memory_mib:
        failures.append(f"peak resident {peak_mib:.0f} MiB over the {args.memory_mib} MiB budget")

    after = snapshot(work)
    allowed = outputs if args.expect_success else set()
    for path in sorted(set(before) | set(after)):
        if before.get(path) == after.get(path):
            continue
        if path in allowed and path not in before:
            continue
        what = "created" if path not in before else "removed" if path not in after else "changed"
        failures.append(f"{what} {path}")
    if failures:
        sys.exit(f"{args.case}: " + "; ".join(failures))


if __name__ == "__main__":
    main()

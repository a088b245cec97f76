#!/usr/bin/python3
"""flipnet-replay stopped by SIGINT, SIGTERM or SIGHUP in the middle of a run leaves no file.

    replay_signal_test.py REPLAY BLOB WORK_DIR

The observations come through a pipe that stays open after the first row, so the replay is
still running, its output file open, when the signal comes. It must end by that signal (the
shell's status 128 + N) and leave the folder as it was: no output and no temporary file.
"""
import os
import signal
import subprocess
import sys
import time


def main():
    replay, blob, work = sys.argv[1:4]
    subprocess.run(["rm", "-rf", work], check=True)
    os.makedirs(work)
    failures = []
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        folder = os.path.join(work, sig.name)
        os.makedirs(folder)
        output = os.path.join(folder, "out.csv")
        child = subprocess.Popen([replay, blob, "--input", "-", "--output", output],
                                 stdin=subprocess.PIPE, stderr=subprocess.PIPE,
                                 restore_signals=True)
        child.stdin.write(b"0.1,0.2\n")
        child.stdin.flush()
        deadline = time.monotonic() + 10
        while not os.listdir(folder) and time.monotonic() < deadline and child.poll() is None:
            time.sleep(0.01)
        seen = sorted(os.listdir(folder))
        if not seen:
            failures.append(f"{sig.name}: no output file appeared within 10 s "
                            f"(exit status {child.poll()})")
            child.kill()
            child.wait()
            continue
        time.sleep(0.1)  # the first row stepped; the replay waits for the second
        child.send_signal(sig)
        try:
            child.wait(timeout=10)
        except subprocess.TimeoutExpired:
            child.kill()
            child.wait()
            failures.append(f"{sig.name}: still running 10 s after the signal")
            continue
        child.stdin.close()
        err = child.stderr.read().decode(errors="replace")
        left = sorted(os.listdir(folder))
        print(f"{sig.name}: file while running {seen}, exit status {child.returncode}, left {left}")
        if child.returncode != -sig:
            failures.append(f"{sig.name}: exit status {child.returncode}, expected -{int(sig)} "
                            f"(ended by the signal); stderr: {err}")
        if left:
            failures.append(f"{sig.name}: left {left} beside the output")
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

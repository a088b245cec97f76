#!/usr/bin/python3
"""Proves bounded_run.py fails a run for each thing it guards: overrunning the time or the memory
budget, the wrong exit status or message, and a stray, changed or removed file; and passes a
clean refusal and a clean success."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
RUNNER = os.path.join(HERE, "bounded_run.py")

# The generator this test hands bounded_run.py: writes the case name into the input file.
GENERATOR = "import sys\nopen(sys.argv[2], 'w').write(sys.argv[1])\n"


def bounded(work, generator, expect, command, *extra):
    run = subprocess.run([sys.executable, RUNNER, "--work", work, "--generator", generator,
                          "--case", "case", "--input", "in.txt", *expect, "--seconds", "3",
                          "--memory-mib", "256", *extra, "--", *command],
                         capture_output=True, text=True)
    return run.returncode == 0, run.stdout + run.stderr


def main():
    failures = []
    with tempfile.TemporaryDirectory() as top:
        generator = os.path.join(top, "generate.py")
        with open(generator, "w") as f:
            f.write(GENERATOR)
        py = [sys.executable, "-c"]
        refuse = ["--expect-error", "bad input"]
        cases = [
            ("a clean refusal", True, refuse,
             py + ["import sys; sys.exit('bad input')"]),
            ("a clean success writing its output", True, ["--expect-success", "--output", "out"],
             py + ["open('@WORK@/out', 'w').write('ok')"]),
            ("overrunning the time", False, refuse,
             py + ["import time, sys; time.sleep(30); sys.exit('bad input')"]),
            ("overrunning the memory", False, refuse,
             py + ["import sys; b = bytearray(512 << 20); sys.exit('bad input')"]),
            ("exit status 0 on bad input", False, refuse, py + ["pass"]),
            ("another message", False, refuse, py + ["import sys; sys.exit('other')"]),
            ("an error after running out of memory", False, refuse,
             py + ["import sys; sys.exit('error: internal: std::bad_alloc; bad input')"]),
            ("a stray file on failure", False, refuse,
             py + ["import sys; open('@WORK@/x.partial', 'w'); sys.exit('bad input')"]),
            ("an output written on failure", False, refuse + ["--output", "out"],
             py + ["import sys; open('@WORK@/out', 'w'); sys.exit('bad input')"]),
            ("the input changed", False, refuse,
             py + ["import sys; open('@INPUT@', 'a').write('!'); sys.exit('bad input')"]),
            ("the input removed", False, refuse,
             py + ["import os, sys; os.remove('@INPUT@'); sys.exit('bad input')"]),
            ("a file beside the output on success", False, ["--expect-success", "--output", "out"],
             py + ["open('@WORK@/out', 'w'); open('@WORK@/out.tmp', 'w')"]),
        ]
        for number, (what, should_pass, expect, command) in enumerate(cases):
            passed, log = bounded(os.path.join(top, f"w{number}"), generator, expect, command)
            if passed != should_pass:
                failures.append(f"{what}: bounded_run {'failed' if not passed else 'passed'}:\n{log}")
            else:
                print(f"ok: {what}")
    if failures:
        sys.exit("\n".join(failures))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Rule 1 of docs/realtime-rules.md, on the sources: every #include of every runtime/**/*.h and
*.cc is on the allowlist below. Prints each offending line; exit status 1 if there is one.
Usage: check_runtime_includes.py RUNTIME_DIR"""
import pathlib
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cxx_text  # noqa: E402

# C++ standard headers that call no OS: the freestanding ones the runtime needs, plus <cmath>
# (libm's pure functions) and <cstring> (mem*/str*). Which functions of them are linked is
# checked again on the symbols (check_runtime_symbols.py): e.g. strerror or std::atomic's
# lock-based fallback would fail there.
STANDARD = {
    "cstddef", "cstdint", "climits", "cfloat", "limits", "type_traits", "initializer_list",
    "atomic", "new", "utility", "array", "cmath", "cstring",
}
# Third-party headers the runtime really uses: Eigen (dense_layer.cc, built with EIGEN_NO_MALLOC)
# and KISS FFT (real_fft*.cc, always given the caller's buffer). What they include in turn is
# theirs; what they link is checked on the symbols.
THIRD_PARTY = {"Eigen/Core", "kiss_fft.h", "kiss_fftr.h"}
# One file may format into a caller's buffer: status.cc's format_status uses std::snprintf only
# (the symbol check allows snprintf in status.cc.o and nothing else of stdio).
PER_FILE = {"status.cc": {"cstdio"}}
# Why the usual suspects are out (any header not allowed fails; these get a reason).
REASONS = {
    "unistd.h": "POSIX system calls", "fcntl.h": "files", "poll.h": "waits",
    "pthread.h": "threads and locks", "signal.h": "signals", "csignal": "signals",
    "sched.h": "the scheduler", "time.h": "clocks (the port's Clock)", "ctime": "clocks",
    "chrono": "clocks (the port's Clock)", "thread": "threads", "mutex": "locks",
    "condition_variable": "locks", "shared_mutex": "locks", "future": "threads and heap",
    "iostream": "I/O and static init", "ostream": "I/O", "istream": "I/O", "fstream": "files",
    "sstream": "I/O and heap", "cstdio": "I/O", "stdio.h": "I/O",
    "cstdlib": "malloc, abort, exit, getenv", "stdlib.h": "malloc, abort, exit, getenv",
    "cassert": "abort and stderr", "assert.h": "abort and stderr", "cerrno": "errno (OS errors)",
    "errno.h": "errno (OS errors)", "memory": "heap", "vector": "heap", "string": "heap",
    "map": "heap", "unordered_map": "heap", "deque": "heap", "list": "heap", "functional": "heap",
    "exception": "-fno-exceptions", "stdexcept": "-fno-exceptions", "typeinfo": "-fno-rtti",
    "malloc.h": "heap", "alloca.h": "unbounded stack",
}
OS_PREFIXES = ("sys/", "linux/", "asm/", "bits/", "net/", "netinet/", "arpa/")

INCLUDE = re.compile(r'^\s*#\s*include\s*(.*)$')


def verdict(path, target):
    """None if `#include target` is allowed in `path`, else the reason."""
    if target.startswith('"') and target.endswith('"'):
        name = target[1:-1]
        return None if name.startswith("runtime/") else "not a runtime/ header"
    if not (target.startswith("<") and target.endswith(">")):
        return "a computed include cannot be checked"
    name = target[1:-1]
    if name in STANDARD or name in THIRD_PARTY or name in PER_FILE.get(path.name, ()):
        return None
    if name in REASONS:
        return REASONS[name]
    if name.startswith(OS_PREFIXES):
        return "an operating-system header"
    return "not on the allowlist"


def check(root):
    failures = []
    files = cxx_text.sources(root)
    for path in files:
        code = cxx_text.code_only(path.read_text(encoding="utf-8"))
        # The raw line keeps <...> and "..." (code_only blanks the quoted name).
        raw = path.read_text(encoding="utf-8").splitlines()
        for number, line in enumerate(code.splitlines(), 1):
            if not INCLUDE.match(line):
                continue
            target = INCLUDE.match(raw[number - 1]).group(1).split("//")[0].split("/*")[0].strip()
            reason = verdict(path, target)
            if reason:
                failures.append(f"{path}:{number}: #include {target}: {reason}")
    return files, failures


if __name__ == "__main__":
    sys.exit(cxx_text.checker_main(sys.argv, __doc__, check, "includes off the allowlist"))

#!/usr/bin/python3
"""Rule 2 of docs/realtime-rules.md, on the sources: no `throw`, `try` or `catch` token in any
runtime/**/*.h or *.cc outside comments and string or character literals. (-fno-exceptions
refuses them in what is compiled; this also covers headers and #if branches this build skips.)
Prints each token found; exit status 1 if there is one.
Usage: check_runtime_no_exceptions.py RUNTIME_DIR"""
import pathlib
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cxx_text  # noqa: E402

TOKEN = re.compile(r"(?<![A-Za-z0-9_])(throw|try|catch)(?![A-Za-z0-9_])")


def check(root):
    files = cxx_text.sources(root)
    failures = []
    for path in files:
        code = cxx_text.code_only(path.read_text(encoding="utf-8"))
        for number, line in enumerate(code.splitlines(), 1):
            for match in TOKEN.finditer(line):
                failures.append(f"{path}:{number}: `{match.group(1)}`")
    return files, failures


if __name__ == "__main__":
    sys.exit(cxx_text.checker_main(sys.argv, __doc__, check, "throw/try/catch tokens"))

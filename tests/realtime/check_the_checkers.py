#!/usr/bin/python3
"""The real-time rule checkers and the layering checker refuse what breaks their rule: each runs
on a small tree or object written here to break it, and must fail and name every offence (and
nothing hidden in comments or strings); the layering checker must also pass a tree that keeps its
table. Exit status 1 if a checker misses one.
Usage: check_the_checkers.py --cxx CXX --nm NM [--objdump OBJDUMP] --work DIR"""
import argparse
import pathlib
import shutil
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
BAD_INCLUDES = ["<unistd.h>", "<sys/mman.h>", "<pthread.h>", "<linux/can.h>", "<fcntl.h>",
                "<time.h>", "<ctime>", "<chrono>", "<thread>", "<mutex>", "<iostream>",
                "<cstdio>", "<cstdlib>", "<vector>", '"ports/linux/loop_driver.h"']
# Each call must reach the object as its own undefined symbol.
BAD_CALLS = {
    "malloc": "p = std::malloc(8)", "free": "std::free(p)", "operator new": "p = new int(1)",
    "operator delete": "delete static_cast<int*>(p)", "printf": 'std::printf("%d", 1)',
    "puts": 'std::puts("x")', "fopen": 'std::fopen("x", "r")', "open": 'open("x", 0)',
    "read": "read(0, p, 1)", "write": "write(1, p, 1)", "ioctl": "ioctl(0, 0)",
    "socket": "socket(0, 0, 0)", "pthread_mutex_lock": "pthread_mutex_lock(&m)",
    "clock_gettime": "clock_gettime(CLOCK_MONOTONIC, &t)", "nanosleep": "nanosleep(&t, &t)",
    "abort": "std::abort()", "snprintf": 'std::snprintf(b, 4, "%d", 1)',
}
BAD_OS = """#include <fcntl.h>
#include <pthread.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
pthread_mutex_t m;
timespec t;
char b[4];
void* p;
void calls(int k) {
  switch (k) {
%s
  }
}
"""
BAD_THROW = """#include <stdexcept>
int f(int k) {
  try {
    if (k) throw std::runtime_error("x");
  } catch (const std::exception&) {
    return 1;
  }
  return 0;
}
"""
NO_EXCEPTIONS_BUT_THROWS = """#include <vector>
int at(const std::vector<int>& v, unsigned i) { return v.at(i); }  // __throw_out_of_range_fmt
"""


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


def expect(failures, what, command, must_name, must_not_name=()):
    rc, out = run(command)
    if rc == 0:
        failures.append(f"{what}: passed, expected a failure:\n{out}")
    for name in must_name:
        if name not in out:
            failures.append(f"{what}: did not name {name}:\n{out}")
    for name in must_not_name:
        if name in out:
            failures.append(f"{what}: reported {name}, which is hidden from the compiler")


# A tree in the shape of the repository and its layering table: `upper` may include `lower`,
# one file of `plumbing` may include `lower`, and `unused` is allowed an edge it never takes.
LAYERING_TABLE = """# layers
<!-- layering:begin -->
| Folder | May include | Why |
|---|---|---|
| `runtime` | — | |
| `runtime/lower` | `runtime` | |
| `tools/upper` | `runtime/lower`, `runtime` | |
| `tools/plumbing` | — | |
| `tools/plumbing/blob_buffer.h` | `runtime` | |
| `tools/unused` | `runtime` | |
| `tools/gone` | — | |
<!-- layering:end -->
"""
LAYERED_FILES = {
    "runtime/base.h": "#include <cstdint>\n",
    "runtime/lower/codec.h": '#include "runtime/base.h"\n',
    "tools/upper/main.cc": '#include "runtime/lower/codec.h"\n#include <runtime/base.h>\n'
                           '#include "helper.h"\n',
    "tools/upper/helper.h": "",
    "tools/plumbing/blob_buffer.h": '#include "runtime/base.h"\n',
    "tools/plumbing/file_io.cc": '#include "tools/plumbing/blob_buffer.h"\n',
    "tools/unused/tool.cc": "#include <vector>\n",
}
# Each wrong edge: the line added to the file, the header it names from the root, and the rule it
# breaks (the checker must give all three, and the line's number).
WRONG_EDGES = {
    "runtime/base.h": ('#include "runtime/lower/codec.h"', "runtime/lower/codec.h",
                       "runtime may not include runtime/lower/"),
    "runtime/tables.h": ('#include "lower/codec.h"', "runtime/lower/codec.h",
                         "runtime may not include runtime/lower/"),
    "tools/plumbing/file_io.cc": ('#include "runtime/base.h"', "runtime/base.h",
                                  "tools/plumbing may not include runtime/"),
    "tools/upper/helper.h": ("#include <tools/plumbing/blob_buffer.h>",
                             "tools/plumbing/blob_buffer.h",
                             "tools/upper may not include tools/plumbing/"),
    "tools/unused/tool.cc": ('#include "tests/missing/helper.h"', "tests/missing/helper.h",
                             "tools/unused may not include tests/missing/"),
}


def write_tree(root, files):
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)


def check_layering_checker(failures, work):
    checker = [sys.executable, str(HERE / "check_layering.py")]
    good = work / "layered"
    if good.exists():
        shutil.rmtree(good)
    write_tree(good, LAYERED_FILES)
    (good / "tools/gone/gone.h").parent.mkdir(parents=True)
    (good / "tools/gone/gone.h").write_text("")
    (good / "table.md").write_text(LAYERING_TABLE.replace("| `tools/unused` | `runtime` |",
                                                          "| `tools/unused` | — |"))
    rc, out = run(checker + [str(good), str(good / "table.md")])
    if rc != 0:
        failures.append(f"check_layering.py: refused a tree that keeps its table:\n{out}")

    bad = work / "layered_badly"
    if bad.exists():
        shutil.rmtree(bad)
    files = dict(LAYERED_FILES)
    offences = []
    for name, (line, target, rule) in WRONG_EDGES.items():
        number = len(files.get(name, "").splitlines()) + 1
        files[name] = files.get(name, "") + line + "\n"
        offences.append(f'{name}:{number}: #include "{target}": {rule}')
    files["tools/upper/main.cc"] += ('// #include "tests/hidden_in_comment/x.h"\n'
                                     'const char* s = "#include \\"tests/hidden_in_string/x.h\\"";\n'
                                     '/*\n#include "tests/hidden_in_block/x.h"\n*/\n'
                                     'const char* r = R"(\n#include "tests/hidden_in_raw/x.h"\n)";\n')
    files["tools/stray/stray.cc"] = '#include "runtime/base.h"\n'
    files["tools/ping/ping.h"] = '#include "tools/pong/pong.h"\n'
    files["tools/pong/pong.h"] = '#include "tools/ping/ping.h"\n'
    write_tree(bad, files)
    (bad / "table.md").write_text(LAYERING_TABLE.replace(
        "<!-- layering:end -->",
        "| `tools/ping` | `tools/pong` | |\n| `tools/pong` | `tools/ping` | |\n<!-- layering:end -->"))
    expect(failures, "check_layering.py", checker + [str(bad), str(bad / "table.md")],
           offences +
           ["tools/stray/: a source folder with no row",
            "`tools/gone` has a row but is no folder",
            "`tools/unused` -> `runtime` is allowed but no #include uses it",
            "the table has a cycle: tools/ping -> tools/pong -> tools/ping"],
           ["hidden_in"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cxx", required=True)
    parser.add_argument("--nm", required=True)
    parser.add_argument("--objdump")
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    work = pathlib.Path(args.work)
    tree = work / "runtime"
    tree.mkdir(parents=True, exist_ok=True)
    failures = []

    lines = [f"#include {h}" for h in BAD_INCLUDES]
    hidden = ['// #include <sys/hidden_in_comment.h>', '/* #include <hidden_in_block.h> */',
              'const char* s = "#include <hidden_in_string.h>";']
    (tree / "bad_includes.cc").write_text("\n".join(lines + hidden) + "\n")
    expect(failures, "check_runtime_includes.py",
           [sys.executable, str(HERE / "check_runtime_includes.py"), str(tree)],
           [f"#include {h}" for h in BAD_INCLUDES], ["hidden_in"])
    (tree / "bad_includes.cc").unlink()

    (tree / "bad_exceptions.h").write_text(
        '// throw try catch in a comment\nconst char* s = "throw";\n'
        "inline int f() {\n  try {\n    throw 1;\n  } catch (...) {\n  }\n  return 0;\n}\n")
    expect(failures, "check_runtime_no_exceptions.py",
           [sys.executable, str(HERE / "check_runtime_no_exceptions.py"), str(tree)],
           ["bad_exceptions.h:4: `try`", "bad_exceptions.h:5: `throw`",
            "bad_exceptions.h:6: `catch`"], ["h:1:", "h:2:"])

    cases = "\n".join(f"    case {i}: {call}; break;" for i, call in enumerate(BAD_CALLS.values()))
    objects = {"bad_os.cc": (BAD_OS % cases, ["-fno-exceptions"]),
               "bad_throw.cc": (BAD_THROW, []),
               "bad_at.cc": (NO_EXCEPTIONS_BUT_THROWS, ["-fno-exceptions"])}
    for name, (text, flags) in objects.items():
        (work / name).write_text(text)
        rc, out = run([args.cxx, "-std=c++17", "-O2", "-c", *flags, str(work / name), "-o",
                       str(work / (name + ".o"))])
        if rc != 0:
            sys.exit(f"cannot compile {name}:\n{out}")
    symbols = [sys.executable, str(HERE / "check_runtime_symbols.py"), "--nm", args.nm]
    expect(failures, "check_runtime_symbols.py --rule os",
           symbols + ["--rule", "os", str(work / "bad_os.cc.o")],
           [f": {name}" for name in BAD_CALLS])
    # 32-bit Arm's EHABI ends cleanups with __cxa_end_cleanup and keeps the landing pads' tables
    # in .ARM.extab; everywhere else: _Unwind_Resume and .gcc_except_table.
    ehabi = "__cxa_end_cleanup" in run([args.nm, str(work / "bad_throw.cc.o")])[1]
    exception_names = ["__cxa_throw", "__cxa_allocate_exception", "__cxa_begin_catch",
                       "__cxa_end_cleanup" if ehabi else "_Unwind_Resume", "personality",
                       "typeinfo for"]
    objdump = ["--objdump", args.objdump] if args.objdump else []
    expect(failures, "check_runtime_symbols.py --rule exceptions",
           symbols + objdump + ["--rule", "exceptions", str(work / "bad_throw.cc.o")],
           exception_names + ([".gcc_except_table"] if args.objdump and not ehabi else []))
    expect(failures, "check_runtime_symbols.py --rule exceptions (-fno-exceptions)",
           symbols + ["--rule", "exceptions", str(work / "bad_at.cc.o")],
           ["std::__throw_out_of_range_fmt"])

    check_layering_checker(failures, work)

    for failure in failures:
        print(failure)
    print(f"checkers: {len(failures)} offences missed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

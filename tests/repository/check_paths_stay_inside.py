#!/usr/bin/python3
"""A clone of the repository alone must build and pass its tests, so no file of it may name a
path outside it. Scans every file git knows (tracked, or new and not ignored; of a binary file,
its runs of printable ASCII) for:
  - relative paths with `..` that leave the repository, resolved both from the file's folder and
    from the root (docs and manifests write root-relative paths), after putting in the root for
    ${PROJECT_SOURCE_DIR}, ${CMAKE_SOURCE_DIR}, $root and ROOT, and the file's folder for
    ${CMAKE_CURRENT_SOURCE_DIR} and $(dirname "$0");
  - Python's Path(__file__).parents[N] past the root, and ROOT.parent;
  - absolute paths into a workplace or a home folder (/work/, /home/, /root/).
Prints FILE:LINE: the path, and exits 1 if there is one.
Usage: check_paths_stay_inside.py REPOSITORY_ROOT
       check_paths_stay_inside.py --self-test   (each kind above is caught, and fair paths are not)"""
import os
import pathlib
import posixpath
import re
import subprocess
import sys

# Written in place of the variables before paths are read, so that a path is one token.
ROOT_VARIABLES = [r"${PROJECT_SOURCE_DIR}", r"${CMAKE_SOURCE_DIR}", r"${root}", r"$root"]
FOLDER_VARIABLES = [r"${CMAKE_CURRENT_SOURCE_DIR}", r'$(dirname "$0")', r'$(dirname "${BASH_SOURCE[0]}")']
_ROOT_MARK, _FOLDER_MARK = "@ROOT@", "@FOLDER@"
# A path-like token with a `..` component (not an ellipsis).
_DOTDOT = re.compile(r"(?:[\w.@${}-]*/)*(?<![\w.])\.\.(?![\w.])(?:/[\w.@${}-]*)*")
_PARENTS = re.compile(r"__file__\)\.resolve\(\)\.parents\[(\d+)\]")
_ROOT_PARENT = re.compile(r"\bROOT\.parent\b")
_ABSOLUTE = re.compile(r"(?<![\w.~])/(?:work|home|root)/[\w.-]+")


def _resolve(path, start):
    """`path` (posix, relative) taken from folder `start` (relative to the root), normalised;
    it starts with `..` when it ends outside the root."""
    return posixpath.normpath(posixpath.join(start, path))


def _outside(resolved):
    return resolved == ".." or resolved.startswith("../")


def escapes_in_line(line, folder, exists):
    """The paths in `line` of a file in `folder` (relative to the root, "" for the root) that
    leave the repository. A path without a variable may be meant from the file's folder or from
    the root: it is fair when one reading names something that exists inside (`exists`, given a
    root-relative path), and caught when it does not and some reading leaves the root."""
    found = []
    marked = line
    for variable in ROOT_VARIABLES:
        marked = marked.replace(variable, _ROOT_MARK)
    for variable in FOLDER_VARIABLES:
        marked = marked.replace(variable, _FOLDER_MARK)
    for m in _DOTDOT.finditer(marked):
        token = m.group(0)
        base = None  # None: resolve from the file's folder and from the root
        for mark, start in ((_ROOT_MARK, ""), (_FOLDER_MARK, folder)):
            if token.startswith(mark):
                token, base = token[len(mark):].lstrip("/"), start
        if "$" in token or "{" in token or "@" in token:
            continue  # a variable this check cannot resolve (a build folder, a loop variable)
        if not re.fullmatch(r"(?:\.\./)*\.\.(?:/[\w.-]*)*|[\w.-]+(?:/[\w.-]*)*", token):
            continue  # not a path: prose such as "1..3" or "a .. b"
        if ".." not in token.split("/") or (base is None and "/" not in token):
            continue  # a bare `..` is prose ("1 .. 5"), not a path
        readings = [_resolve(token, start) for start in ([base] if base is not None else [folder, ""])]
        if any(_outside(r) for r in readings) and not any(not _outside(r) and exists(r) for r in readings):
            found.append(m.group(0).replace(_ROOT_MARK, "<root>").replace(_FOLDER_MARK, "<folder>"))
    depth = len(pathlib.PurePosixPath(folder).parts)
    for m in _PARENTS.finditer(line):
        if int(m.group(1)) > depth:  # parents[0] is the file's own folder
            found.append(m.group(0))
    found += [m.group(0) for m in _ROOT_PARENT.finditer(line)]
    found += [m.group(0) for m in _ABSOLUTE.finditer(line)]
    return found


THIS_FILE = "tests/repository/check_paths_stay_inside.py"


def repository_files(root):
    listed = subprocess.run(["git", "-C", str(root), "ls-files", "-z", "--cached", "--others",
                             "--exclude-standard"], check=True, capture_output=True).stdout
    return sorted({name for name in listed.decode().split("\0") if name})


def text_lines(data):
    """A text file's lines; for a binary file (checkpoints, blobs), its runs of printable ASCII,
    where a blob's metadata or a pickle's strings would name a path (numbered by run)."""
    if b"\0" not in data[:8192]:
        return data.decode("utf-8", "replace").splitlines()
    return [run.decode("ascii") for run in re.findall(rb"[\x20-\x7e]{6,}", data)]


def check_tree(root):
    root = pathlib.Path(root).resolve()
    problems = 0
    scanned = 0
    for name in repository_files(root):
        if name == THIS_FILE:
            continue  # its self-test table names such paths on purpose
        path = root / name
        if not path.is_file():
            continue  # deleted in the work tree, not yet in the index
        data = path.read_bytes()
        scanned += 1
        folder = posixpath.dirname(name)
        for number, line in enumerate(text_lines(data), 1):
            for path_text in escapes_in_line(line, folder, lambda rel: (root / rel).exists()):
                print(f"{name}:{number}: names a path outside the repository: {path_text}")
                problems += 1
    print(f"{scanned} files scanned, {problems} paths outside the repository")
    return 1 if problems else 0


# (file's folder, line, must be caught)
SELF_TEST = [
    ("tests", 'set(x ${PROJECT_SOURCE_DIR}/../shared/fixtures)', True),
    ("tests/export", "set(runs ${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/gops)", True),
    ("docs", "The rules come from `../shared/notes/can-signals.md`.", True),
    ("docs", "see ../../outside.md", True),
    ("scripts", 'root=$(cd "$(dirname "$0")/../.." && pwd)', True),
    ("tests/golden", 'ROOT = Path(__file__).resolve().parents[3]', True),
    ("tests/golden", 'GOPS = ROOT.parent / "shared" / "fixtures"', True),
    ("tests/golden", '"checkpoint": "../shared/fixtures/gops/run",', True),
    ("scripts", 'cp "$root/../shared/x" .', True),
    ("scripts", 'parent="$root/.."', True),
    ("", "fixtures are in /work/shared/fixtures", True),
    ("docs", "cd /home/me/flipnet && make", True),
    # Fair: inside the repository, or not a path at all.
    ("tests/export", "set(x ${CMAKE_CURRENT_SOURCE_DIR}/../golden/cases)", False),
    ("scripts", 'root=$(cd "$(dirname "$0")/.." && pwd)', False),
    ("tests/golden", 'ROOT = Path(__file__).resolve().parents[2]', False),
    ("tests/golden", '"checkpoint": "tests/golden/cases/a/policy.pt",', False),
    ("docs", "See ../README.md and tests/fixtures/third_party/README.md.", False),
    ("tests/golden/cases/a", '"checkpoint": "../../cases/b/policy.pt",', False),
    ("tests", "set(out ${CMAKE_BINARY_DIR}/../elsewhere)", False),
    ("docs", "indices 0..3 and the range 1 .. 5; a/../b", False),
    ("", "/usr/bin/python3 and /usr/share/common-licenses/Apache-2.0", False),
]


SELF_TEST_FILES = {"README.md", "tests/golden/cases/b/policy.pt", "tests/golden/cases/c.pt"}


def self_test():
    failures = 0
    exists = lambda rel: rel in SELF_TEST_FILES or any(f.startswith(rel + "/") for f in SELF_TEST_FILES)
    for folder, line, caught in SELF_TEST:
        got = bool(escapes_in_line(line, folder, exists))
        if got != caught:
            print(f"self-test: {'missed' if caught else 'wrongly flagged'} in {folder or '.'}/: {line}")
            failures += 1
    # A blob's metadata inside binary bytes is read as lines too.
    blob = b"FLIP\0\x01\xff" + b"\nsource_path=../shared/fixtures/gops/run\n" + b"\0\x02"
    if not any(escapes_in_line(line, "tests/fuzz", exists) for line in text_lines(blob)):
        print("self-test: missed a path in a binary file's printable bytes")
        failures += 1
    print(f"self-test: {len(SELF_TEST) + 1 - failures} of {len(SELF_TEST) + 1} cases right")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.dont_write_bytecode = True
    if sys.argv[1:] == ["--self-test"]:
        sys.exit(self_test())
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit(__doc__)
    sys.exit(check_tree(sys.argv[1]))

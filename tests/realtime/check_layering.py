#!/usr/bin/python3
"""The layering of docs/architecture.md, on the sources: every #include from one source folder
into another (runtime/, ports/, tools/, microbench/, tests/) is an edge of the doc's table, every
source folder has a row, every edge of the table is used, and the table has no cycle. A row may
name one file instead of a folder: that file then follows its own row, not its folder's. The
table between the doc's `layering:begin` and `layering:end` marks is the one place the edges are
written. Prints each offence; exit status 1 if there is one.
Usage: check_layering.py REPOSITORY_ROOT [TABLE_DOC]   (TABLE_DOC: docs/architecture.md)"""
import pathlib
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cxx_text  # noqa: E402

TOPS = ("runtime", "ports", "tools", "microbench", "tests")
INCLUDE = re.compile(r'^\s*#\s*include\s*(.*)$')
BEGIN, END = "<!-- layering:begin -->", "<!-- layering:end -->"
# A row: | `folder` | `a`, `b` | why |  ("—" where a folder includes no other).
ROW = re.compile(r"^\|\s*`([^`]+)`\s*\|([^|]*)\|")
NAME = re.compile(r"`([^`]+)`")


def read_table(doc):
    """{folder: set of folders it may include}, and the problems of the table itself."""
    lines = doc.read_text(encoding="utf-8").splitlines()
    if BEGIN not in lines or END not in lines:
        return {}, [f"{doc}: no {BEGIN} ... {END} table"]
    table, problems = {}, []
    for number in range(lines.index(BEGIN) + 1, lines.index(END)):
        row = ROW.match(lines[number])
        if not row:
            continue
        folder = row.group(1)
        if folder in table:
            problems.append(f"{doc}:{number + 1}: `{folder}` has a second row")
        table[folder] = set(NAME.findall(row.group(2)))
    if not table:
        problems.append(f"{doc}: the layering table has no row")
    return table, problems


def cycles(table):
    """Each cycle of the table's folder graph once, as "a -> b -> a" (a file row counts as its
    folder)."""
    graph = {}
    for row, allowed in table.items():
        is_file = row.endswith(tuple(cxx_text.SOURCE_SUFFIXES))
        folder = pathlib.PurePosixPath(row).parent.as_posix() if is_file else row
        graph.setdefault(folder, set()).update(a for a in allowed if a != folder)
    found, done = [], set()

    def visit(folder, path):
        if folder in path:
            loop = path[path.index(folder):] + [folder]
            found.append(" -> ".join(loop))
            return
        if folder in done:
            return
        for target in sorted(graph.get(folder, ())):
            visit(target, path + [folder])
        done.add(folder)

    for folder in sorted(graph):
        visit(folder, [])
    return found


def include_target(root, path, text):
    """The repository path an #include names, or None for a standard or third-party header."""
    text = text.split("//")[0].split("/*")[0].strip()
    if len(text) < 2 or (text[0], text[-1]) not in (('"', '"'), ("<", ">")):
        return None
    name = text[1:-1]
    if text[0] == '"' and (path.parent / name).is_file():  # beside the file, or below it
        return (path.parent / name).resolve().relative_to(root)
    if name.split("/")[0] in TOPS:
        return pathlib.PurePosixPath(name)
    return None


def folder_of(relative):
    return relative.parent.as_posix()


def check(root_text, doc=None):
    root = pathlib.Path(root_text).resolve()
    doc = pathlib.Path(doc) if doc else root / "docs" / "architecture.md"
    table, failures = read_table(doc)
    files = [p for top in TOPS if (root / top).is_dir() for p in cxx_text.sources(root / top)]
    folders, used = set(), set()
    for path in files:
        relative = path.relative_to(root)
        folder = folder_of(relative)
        folders.add(folder)
        # The row that rules this file: its own, if it has one, else its folder's.
        source = relative.as_posix() if relative.as_posix() in table else folder
        if source != folder:
            folders.add(source)
        raw = path.read_text(encoding="utf-8").splitlines()
        code = cxx_text.code_only("\n".join(raw) + "\n").splitlines()
        for number, line in enumerate(code, 1):
            if not INCLUDE.match(line):
                continue
            target = include_target(root, path, INCLUDE.match(raw[number - 1]).group(1))
            if target is None or folder_of(target) == folder:
                continue
            edge = (source, folder_of(target))
            if source in table and edge[1] in table[source]:
                used.add(edge)
            else:
                failures.append(f"{relative}:{number}: #include \"{target}\": {source} may not "
                                f"include {edge[1]}/ (not in {doc.name}'s table)")
    for loop in cycles(table):
        failures.append(f"{doc.name}: the table has a cycle: {loop}")
    for folder in sorted(folders - set(table)):
        failures.append(f"{folder}/: a source folder with no row in {doc.name}'s table")
    for folder in sorted(set(table) - folders):
        failures.append(f"{doc.name}: `{folder}` has a row but is no folder with a .h or .cc, "
                        f"nor such a file")
    for folder in sorted(set(table) & folders):
        for allowed in sorted(table[folder]):
            if (folder, allowed) not in used:
                failures.append(f"{doc.name}: `{folder}` -> `{allowed}` is allowed but no "
                                f"#include uses it (drop it from the table)")
    return files, failures


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    found, offences = check(*sys.argv[1:])
    if not found:
        sys.exit(f"no .h or .cc under {sys.argv[1]}")
    for offence in offences:
        print(offence)
    print(f"{len(found)} files, {len(offences)} layering offences")
    sys.exit(1 if offences else 0)

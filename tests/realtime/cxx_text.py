"""C++ source text for the real-time rule checkers: the files of a tree, and each file's code with
comments, string and character literals blanked (newlines kept, so line numbers stay right)."""
import pathlib
import re
import sys

SOURCE_SUFFIXES = {".h", ".cc"}


def sources(root):
    """Every .h and .cc under root, sorted."""
    root = pathlib.Path(root)
    return sorted(p for p in root.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())


_RAW = re.compile(r'R"([^()\\\s]{0,16})\(')


def code_only(text):
    """text with // and /* */ comments and "...", '...' and R"(...)" literals replaced by
    spaces (quotes kept, so a literal still separates tokens)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and _RAW.match(text, i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = _RAW.match(text, i)
            end = text.find(")" + m.group(1) + '"', m.end())
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('"' + re.sub(r"[^\n]", " ", text[i + 1:j - 1]) + '"')
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator: 1'000'000
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def checker_main(argv, usage, check, offences):
    """The command line of a source checker: `checker.py ROOT`. Prints each failure and a count
    of files and `offences`; exit 1 if any failed, and a message if ROOT holds no source."""
    if len(argv) != 2:
        sys.exit(usage)
    files, failures = check(argv[1])
    if not files:
        sys.exit(f"no .h or .cc under {argv[1]}")
    for failure in failures:
        print(failure)
    print(f"{len(files)} files, {len(failures)} {offences}")
    return 1 if failures else 0

#!/usr/bin/python3
"""Every Catch test case in tests/ must run under CTest, one CTest entry each. catch_discover_tests
splits a name at ';' (a CMake list separator) into entries that match no case, and Catch passes a
filter that matches nothing, so such a case silently never runs; two cases of one name are one
entry. Reads the TEST_CASE("name" ...) lines of every .cc file under the folder given, prints
FILE:LINE: what is wrong, and exits 1 if anything is.
Usage: check_test_names.py TESTS_DIR
       check_test_names.py --self-test   (a ';' and a repeated name are caught, fair names are not)"""
import os
import re
import sys
import tempfile

# The name is the first string literal; adjacent literals ("a" "b") are joined as C++ joins them.
_CASE = re.compile(r'\bTEST_CASE(?:_METHOD)?\s*\(\s*(?:\w+\s*,\s*)?((?:"(?:[^"\\]|\\.)*"\s*)+)')
_LITERAL = re.compile(r'"((?:[^"\\]|\\.)*)"')


def findings(tests_dir):
    seen = {}
    found = []
    for folder, _, names in sorted(os.walk(tests_dir)):
        for name in sorted(names):
            if not name.endswith(".cc"):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8", errors="replace") as f:
                text = f.read()
            for match in _CASE.finditer(text):
                case = "".join(_LITERAL.findall(match.group(1)))
                line = text.count("\n", 0, match.start()) + 1
                where = f"{os.path.relpath(path, tests_dir)}:{line}"
                if ";" in case:
                    found.append(f"{where}: test case '{case}' has a ';': CTest would never run it")
                # Cases of one binary share a namespace; across binaries a prefix may tell them
                # apart, but one name for two things misleads a reader anyway.
                if case in seen:
                    found.append(f"{where}: test case '{case}' is also {seen[case]}")
                else:
                    seen[case] = where
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def write(name, body):
            with open(os.path.join(root, name), "w") as f:
                f.write(body)
        write("a.cc", 'TEST_CASE("fair name, with a comma", "[x]") {}\n'
                      'TEST_CASE("split; in two") {}\n'
                      'TEST_CASE("joined " "across; literals") {}\n')
        write("b.cc", 'TEST_CASE_METHOD(Fixture, "fair name, with a comma") {}\n'
                      'TEST_CASE("escaped \\" quote") {}\n')
        got = findings(root)
    expected = ["a.cc:2: test case 'split; in two' has a ';'",
                "a.cc:3: test case 'joined across; literals' has a ';'",
                "b.cc:1: test case 'fair name, with a comma' is also a.cc:1"]
    ok = len(got) == len(expected) and all(g.startswith(e) for g, e in zip(got, expected))
    print("\n".join(got))
    print("check_test_names self-test: " + ("passed" if ok else "FAILED"))
    return 0 if ok else 1


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    found = findings(argv[1])
    print("\n".join(found) if found else "check_test_names: every test case runs under CTest")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

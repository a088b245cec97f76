#!/usr/bin/python3
"""Writes tests/dbc/fixtures/<name>.json: canmatrix's reading of each tests/fixtures/third_party/dbc file.

Run by hand with Debian's python3-canmatrix (apt-get install python3-canmatrix; cantools is not in
Debian 12): /usr/bin/python3 tests/dbc/make_reference.py
The summaries are committed; the build never runs this script. test_reader_matches_reference.cc
compares flipnet's DBC reader with them, and lists there where canmatrix itself departs from the
DBC text (also in docs/dbc.md, "Reference and tests").

What is recorded is canmatrix's result as it is, with two normalisations only:
* start bits in DBC numbering (canmatrix keeps Motorola starts in its own MSB0 numbering);
* text: canmatrix decodes every byte as Latin-1; its text is turned back into the file's bytes and
  decoded as flipnet does (UTF-8 if valid, else Latin-1), and runs of white space become one space
  (canmatrix strips each line of a multi-line comment).
canmatrix prints "error with line no: N" and goes on when a line throws; those lines are recorded
under "reference_errors" so the test can tell what canmatrix skipped.
"""
import contextlib
import glob
import io
import json
import os
import re
import subprocess

import canmatrix
import canmatrix.formats.dbc

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "fixtures", "dbc"))
OUT = os.path.join(HERE, "fixtures")


def text(value):
    if value is None:
        return ""
    raw = str(value).encode("iso-8859-1")
    try:
        decoded = raw.decode("utf-8")
    except UnicodeDecodeError:
        decoded = raw.decode("iso-8859-1")
    return re.sub(r"\s+", " ", decoded).strip()


def mux_role(signal):
    # canmatrix: multiplex == "Multiplexor" for M and for mNM (it drops N of mNM, keeping
    # is_multiplexer); an int N for mN; None otherwise.
    if signal.multiplex == "Multiplexor":
        return "M"
    if signal.multiplex is not None:
        return "m%d" % int(signal.multiplex)
    return ""


def number(value):
    # Integral values as JSON integers keep the summary short; the test reads both as double.
    as_float = float(value)
    return int(as_float) if as_float.is_integer() and abs(as_float) < 2**53 else as_float


def without_empty(fields, optional):
    return {k: v for k, v in fields.items() if k not in optional or v}


def signal_summary(signal):
    intel = bool(signal.is_little_endian)
    fields = {
        "name": signal.name,
        "start": signal.get_startbit(bit_numbering=1),
        "length": int(signal.size),
        "order": "intel" if intel else "motorola",
        "signed": bool(signal.is_signed),
        "float": bool(signal.is_float),
        "factor": number(signal.factor),
        "offset": number(signal.offset),
        "min": number(signal.min),
        "max": number(signal.max),
        "mux": mux_role(signal),
        "unit": text(signal.unit),
        "receivers": sorted(r for r in signal.receivers if r),
        "values": {str(int(k)): text(v) for k, v in sorted(signal.values.items(), key=lambda kv: int(kv[0]))},
        "comment": text(signal.comment),
    }
    # Absent means empty or false: most signals are integers without unit, values, comment or mux.
    return without_empty(fields, ("float", "mux", "unit", "receivers", "values", "comment"))


def frame_summary(frame):
    fields = {
        "name": frame.name,
        "id": frame.arbitration_id.id,
        "extended": bool(frame.arbitration_id.extended),
        "length": int(frame.size),
        "cycle_time_ms": int(frame.cycle_time),
        "fd": bool(frame.is_fd),
        "transmitters": list(frame.transmitters),
        "comment": text(frame.comment),
        "signals": [signal_summary(s) for s in frame.signals],
    }
    return without_empty(fields, ("comment",))


def package_version():
    # canmatrix.__version__ is "0+unknown" in Debian's build; dpkg knows the real one.
    try:
        return subprocess.run(["dpkg-query", "-W", "-f=${Version}", "python3-canmatrix"],
                              capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def summarize(path):
    printed = io.StringIO()
    with open(path, "rb") as f, contextlib.redirect_stdout(printed):
        db = canmatrix.formats.dbc.load(f)
    lines = open(path, "rb").read().decode("iso-8859-1").splitlines()
    errors = [int(n) for n in re.findall(r"error with line no: (\d+)", printed.getvalue())]
    return {
        "source": "canmatrix (Debian python3-canmatrix %s)" % package_version(),
        "file": os.path.basename(path),
        "reference_errors": [{"line": n, "text": lines[n - 1].strip()} for n in errors],
        "nodes": sorted(e.name for e in db.ecus),
        "messages": [frame_summary(f) for f in db.frames],
    }


def write(summary, out_path):
    # One message header and one signal per line: small diffs when canmatrix changes.
    parts = ["{\n"]
    for key in ("source", "file", "reference_errors", "nodes"):
        parts.append("  %s: %s,\n" % (json.dumps(key), json.dumps(summary[key], ensure_ascii=False)))
    parts.append('  "messages": [\n')
    for i, message in enumerate(summary["messages"]):
        head = {k: v for k, v in message.items() if k != "signals"}
        parts.append("    {%s,\n" % json.dumps(head, ensure_ascii=False)[1:-1])
        parts.append('     "signals": [\n')
        signals = [json.dumps(s, ensure_ascii=False) for s in message["signals"]]
        parts.append(",\n".join("       " + s for s in signals))
        parts.append("\n     ]}%s\n" % ("," if i + 1 < len(summary["messages"]) else ""))
    parts.append("  ]\n}\n")
    with open(out_path, "w", encoding="utf-8") as f:
        f.write("".join(parts))


def main():
    os.makedirs(OUT, exist_ok=True)
    for path in sorted(glob.glob(os.path.join(SHARED, "*.dbc"))):
        summary = summarize(path)
        name = os.path.splitext(os.path.basename(path))[0] + ".json"
        write(summary, os.path.join(OUT, name))
        json.load(open(os.path.join(OUT, name), encoding="utf-8"))  # the writer made valid JSON
        n_signals = sum(len(m["signals"]) for m in summary["messages"])
        print("%s: %d messages, %d signals, %d lines canmatrix rejected" % (
            name, len(summary["messages"]), n_signals, len(summary["reference_errors"])))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Writes one hostile or oversized DBC file for the bounded tests of tests/dbc/CMakeLists.txt.

    make_hostile_dbc.py CASE OUTPUT

Each case has a single defect at the size that used to cost quadratic time or gigabytes, or sits
exactly at a limit of tools/dbc/dbc_limits.h to show it is still read, in time linear in its size.
The limits are repeated here (the tests name them); tools/dbc/dbc_limits.h justifies each value.
"""
import sys

MAX_MESSAGES = 65536
MAX_SIGNALS_PER_MESSAGE = 4096
MAX_SIGNALS = 262144
MAX_NODES = 4096
MAX_VALUE_ENTRIES = 65536
MAX_ENTRIES = 1 << 20
MAX_WARNINGS = 10000
MAX_LINE_BYTES = 1 << 20
MAX_DBC_BYTES = 64 << 20

HEADER = 'VERSION ""\n\nNS_ :\n\nBS_:\n\nBU_: ECU\n\n'


def messages(count):
    # Extended ids (bit 31 set), one 8-bit signal each: a file without a single warning.
    lines = [HEADER]
    for i in range(count):
        lines.append(f"BO_ {0x80000000 + i} M{i}: 8 ECU\n SG_ S{i} : 0|8@1+ (1,0) [0|255] \"\" ECU\n\n")
    return "".join(lines)


def signals_in_one_message(count):
    # 1-bit signals at bit 0: inside the payload (no warning); overlaps are not the reader's concern.
    lines = [HEADER, "BO_ 1 Big: 64 ECU\n"]
    for i in range(count):
        lines.append(f" SG_ S{i} : 0|1@1+ (1,0) [0|1] \"\" ECU\n")
    return "".join(lines)


def signals_in_many_messages(count):
    lines = [HEADER]
    for i in range(count):
        if i % MAX_SIGNALS_PER_MESSAGE == 0:
            lines.append(f"BO_ {i // MAX_SIGNALS_PER_MESSAGE} M{i // MAX_SIGNALS_PER_MESSAGE}: 64 ECU\n")
        lines.append(f" SG_ S{i} : 0|1@1+ (1,0) [0|1] \"\" ECU\n")
    return "".join(lines)


def nodes(count, distinct=True):
    # BU_ lists may span lines: 100 names a line keeps every line short.
    names = [f"N{i}" if distinct else "N" for i in range(count)]
    rows = [" ".join(names[i:i + 100]) for i in range(0, count, 100)]
    return 'VERSION ""\n\nNS_ :\n\nBS_:\n\nBU_: ' + "\n ".join(rows) + "\n\nBO_ 1 M: 8 N\n"


def value_table(count):
    rows = [" ".join(f'{i} "v{i}"' for i in range(start, min(count, start + 100)))
            for start in range(0, count, 100)]
    return HEADER + "VAL_TABLE_ Big " + "\n ".join(rows) + " ;\n"


def receivers(count):
    # Receivers continue on the next line until a keyword starts one.
    rows = [",".join("ECU" for _ in range(min(1000, count - start)))
            for start in range(0, count, 1000)]
    return HEADER + "BO_ 1 M: 8 ECU\n SG_ S : 0|8@1+ (1,0) [0|255] \"\" " + ",\n".join(rows) + "\n"


def write(path, text):
    with open(path, "w", encoding="ascii", newline="\n") as out:
        out.write(text)


def float32_binding(speed_scaling):
    # pendulum's policy: 3 inputs, 1 output; Speed carries the scaling under test.
    return (HEADER +
            "BO_ 256 Sensors: 8 ECU\n"
            " SG_ Angle : 0|16@1- (0.001,0) [-32|32] \"rad\" ECU\n"
            " SG_ Rate : 16|16@1- (0.001,0) [-32|32] \"rad/s\" ECU\n"
            f" SG_ Speed : 32|8@1+ {speed_scaling} \"\" ECU\n\n"
            "BO_ 512 Command: 8 ECU\n"
            " SG_ Torque : 0|16@1- (0.001,0) [-2|2] \"Nm\" ECU\n")


def main():
    case, path = sys.argv[1], sys.argv[2]
    if case == "messages_over_the_limit":
        write(path, messages(100000))
    elif case == "messages_at_the_limit":
        write(path, messages(MAX_MESSAGES))
    elif case == "signals_in_one_message_over_the_limit":
        write(path, signals_in_one_message(100000))
    elif case == "signals_in_one_message_at_the_limit":
        write(path, signals_in_one_message(MAX_SIGNALS_PER_MESSAGE))
    elif case == "signals_over_the_limit":
        write(path, signals_in_many_messages(MAX_SIGNALS + 1))
    elif case == "nodes_over_the_limit":
        write(path, nodes(100000))
    elif case == "nodes_at_the_limit":
        write(path, nodes(MAX_NODES))
    elif case == "repeated_nodes_over_the_warning_limit":
        write(path, nodes(100000, distinct=False))
    elif case == "value_table_over_the_limit":
        write(path, value_table(100000))
    elif case == "receivers_over_the_entry_limit":
        write(path, receivers(MAX_ENTRIES + 1))
    elif case == "megabytes_of_parentheses":
        # 48 MiB of '(' in lines of 1000: the reader stops at the first.
        write(path, ("(" * 1000 + "\n") * (48 << 10))
    elif case == "megabytes_of_parentheses_in_a_skipped_statement":
        # The same inside an EV_ statement, which the reader skips to its end: read in one pass.
        write(path, HEADER + "EV_ " + ("(" * 1000 + "\n") * (48 << 10))
    elif case == "line_over_the_limit":
        write(path, HEADER + "CM_ \"" + "x" * MAX_LINE_BYTES + "\";\n")
    elif case == "file_over_the_limit":
        # Sparse: no disk space, and every byte reads as NUL.
        write(path, HEADER)
        with open(path, "r+b") as out:
            out.truncate(MAX_DBC_BYTES + 1)
    elif case == "signal_scaling_beyond_float32":
        # Raw 0 decodes to 0, every other raw value beyond float32.
        write(path, float32_binding("(1e308,0) [0|0]"))
    elif case == "signal_range_beyond_float32":
        write(path, float32_binding("(1,0) [0|1e39]"))
    else:
        sys.exit(f"unknown case {case}")


if __name__ == "__main__":
    main()

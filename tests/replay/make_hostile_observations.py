#!/usr/bin/python3
"""Writes one hostile observation CSV for a bounded test of flipnet-replay.

    make_hostile_observations.py CASE PATH

line_of_1_gib: one line of 1 GiB and no line end, the size std::getline once buffered whole.
The first 8 MiB (twice the reader's line limit, where the refusal must come) are digits; the rest
is a hole that reads as zero bytes, so the file costs no disk and no time to make.
"""
import sys

MIB = 1 << 20


def line_of_1_gib(path):
    with open(path, "wb") as out:
        out.write(b"0" * (8 * MIB))
        out.truncate(1 << 30)


CASES = {"line_of_1_gib": line_of_1_gib}

if __name__ == "__main__":
    CASES[sys.argv[1]](sys.argv[2])

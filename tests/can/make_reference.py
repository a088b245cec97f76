#!/usr/bin/python3
"""Writes tests/can/fixtures/canmatrix_reference.csv: random signals packed by an independent DBC
implementation, for tests/can/test_codec_matches_canmatrix_reference.cc.

Run by hand, never in the build:  /usr/bin/python3 tests/can/make_reference.py
Needs Debian's python3-canmatrix (cantools is not packaged in Debian 12; canmatrix is).

Each frame gets 1-4 non-overlapping signals (both byte orders, signed and unsigned, float32 and
float64, odd start bits, classic and CAN FD lengths). The signals are written as DBC text and
loaded with canmatrix's DBC reader, so start bits go through its own DBC convention (Motorola start
= MSB). canmatrix then turns each physical value into raw (Signal.phys2raw), packs the frame
(Frame.encode) and decodes it again (Frame.decode); the script stops if any of those disagree.

Values are chosen so that every rounding rule gives the same raw value: integer physical values
are exact multiples of the factor (raw * factor + offset, computed in decimal), floats are scaled
only by powers of two, and the script checks that the C++ computation (raw = (phys - offset) /
factor in IEEE double, rounded) lands on the same raw value, so the C++ test can compare encoded
bytes exactly.
"""
import decimal
import pathlib
import random
import struct

import canmatrix.formats

SEED = 20261213
FRAMES = 200
VALID_LENGTHS = [1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8, 12, 16, 20, 24, 32, 48, 64, 64]
INT_SCALINGS = [("1", "0"), ("1", "0"), ("0.1", "0"), ("0.01", "250"), ("0.5", "-40"),
                ("2", "0"), ("0.25", "-100"), ("0.001", "0"), ("0.0625", "0"), ("10", "-1000"),
                ("-0.5", "0"), ("0.05", "1.5")]
F32_SCALINGS = [("1", "0"), ("1", "0"), ("0.5", "0"), ("2", "10"), ("0.25", "-2.5")]
F64_SCALINGS = [("1", "0"), ("1", "0"), ("0.5", "0"), ("4", "0")]
D = decimal.Decimal
decimal.getcontext().prec = 60


def motorola_msb_position(start):
    return 8 * (start // 8) + (7 - start % 8)


def occupied(order, start, length):
    """Absolute payload bits (8 * byte + bit, bit 0 = LSB) a signal covers."""
    if order == 1:
        return {start + i for i in range(length)}
    msb = motorola_msb_position(start)
    return {8 * (p // 8) + 7 - p % 8 for p in range(msb, msb + length)}


def fits(order, start, length, size):
    first = start if order == 1 else motorola_msb_position(start)
    return first + length <= 8 * size


def round_half_away(x):
    # In decimal: x + 0.5 in double would itself round (to even) once |x| >= 2^52.
    return int(D(x).to_integral_value(rounding=decimal.ROUND_HALF_UP))


def pick_raw(rng, length, signed):
    low, high = (-(1 << (length - 1)), (1 << (length - 1)) - 1) if signed else (0, (1 << length) - 1)
    choice = rng.random()
    if choice < 0.15:
        return low
    if choice < 0.30:
        return high
    if choice < 0.35:
        return 0
    return rng.randint(low, high)


def representable(raw, factor, offset):
    """Whether the C++ encode path (double arithmetic) recovers raw from the decimal physical."""
    phys = float(D(raw) * D(factor) + D(offset))
    return round_half_away((phys - float(offset)) / float(factor)) == raw


def pick_integer(rng, length, signed):
    for _ in range(100):
        factor, offset = rng.choice(INT_SCALINGS)
        raw = pick_raw(rng, length, signed)
        if representable(raw, factor, offset):
            return factor, offset, raw
    # 64-bit extremes with unit scaling: keep raws that a double holds exactly.
    raw = pick_raw(rng, length, signed)
    raw = raw >> 11 << 11 if raw >= 0 else -((-raw) >> 11 << 11)
    assert representable(raw, "1", "0")
    return "1", "0", raw


def pick_float(rng, value_type):
    if value_type == 1:
        factor, offset = rng.choice(F32_SCALINGS)
        raw_value = struct.unpack(">f", struct.pack(">f", rng.uniform(-1e4, 1e4)))[0]
        if rng.random() < 0.2:
            raw_value = struct.unpack(">f", struct.pack(">f", rng.choice([1e30, -3e-20, 0.0])))[0]
        bits = struct.unpack(">I", struct.pack(">f", raw_value))[0]
    else:
        factor, offset = rng.choice(F64_SCALINGS)
        raw_value = rng.choice([rng.uniform(-1e6, 1e6), rng.uniform(-1, 1) * 1e300, 1e-300])
        bits = struct.unpack(">Q", struct.pack(">d", raw_value))[0]
    phys = D(raw_value) * D(factor) + D(offset)
    # The C++ encode: (phys - offset) / factor in double, then float32 conversion if needed.
    back = (float(phys) - float(offset)) / float(factor)
    packed = struct.pack(">f", back) if value_type == 1 else struct.pack(">d", back)
    again = struct.unpack(">I" if value_type == 1 else ">Q", packed)[0]
    if again != bits:
        return None
    return factor, offset, bits, phys


def make_frame(rng, index):
    size = rng.choice(VALID_LENGTHS)
    used = set()
    signals = []
    for number in range(rng.randint(1, 4)):
        for _ in range(200):
            order = rng.choice([0, 1])
            roll = rng.random()
            value_type = 0 if roll < 0.7 or size < 4 else (1 if roll < 0.85 or size < 8 else 2)
            if value_type == 0:
                length = rng.choice([1, 2, 3, 7, 8, 9, 12, 15, 16, 17, 24, 31, 32, 33, 48, 53,
                                     63, 64, rng.randint(1, 64)])
            else:
                length = 32 if value_type == 1 else 64
            if length > 8 * size:
                continue
            start = rng.randrange(8 * size)
            if not fits(order, start, length, size):
                continue
            bits = occupied(order, start, length)
            if bits & used:
                continue
            signed = rng.choice([0, 1]) if value_type == 0 else 1
            if value_type == 0:
                factor, offset, raw = pick_integer(rng, length, signed)
                phys = D(raw) * D(factor) + D(offset)
                raw_bits = raw & ((1 << length) - 1)
            else:
                picked = pick_float(rng, value_type)
                if picked is None:
                    continue
                factor, offset, raw_bits, phys = picked
                raw = None
            # Some signals carry their full DBC range, the rest [0|0] (no range).
            minimum, maximum = "0", "0"
            if value_type == 0 and rng.random() < 0.4:
                low, high = ((-(1 << (length - 1)), (1 << (length - 1)) - 1) if signed
                             else (0, (1 << length) - 1))
                ends = sorted([D(low) * D(factor) + D(offset), D(high) * D(factor) + D(offset)])
                minimum, maximum = str(ends[0]), str(ends[1])
            used |= bits
            signals.append(dict(name="S%d_%d" % (index, number), order=order, start=start,
                                length=length, signed=signed, value_type=value_type,
                                factor=factor, offset=offset, minimum=minimum, maximum=maximum,
                                raw=raw, raw_bits=raw_bits, phys=phys))
            break
    return size, signals


def dbc_text(frames):
    lines = ['VERSION ""', "", "BU_: ECU", ""]
    for index, (size, signals) in enumerate(frames):
        lines.append("BO_ %d F%d: %d ECU" % (0x100 + index, index, size))
        for s in signals:
            lines.append(' SG_ %s : %d|%d@%d%s (%s,%s) [%s|%s] "" Vector__XXX' % (
                s["name"], s["start"], s["length"], s["order"], "-" if s["signed"] else "+",
                s["factor"], s["offset"], s["minimum"], s["maximum"]))
        lines.append("")
    for index, (size, signals) in enumerate(frames):
        for s in signals:
            if s["value_type"]:
                lines.append("SIG_VALTYPE_ %d %s : %d;" % (0x100 + index, s["name"], s["value_type"]))
    return "\n".join(lines) + "\n"


def main():
    rng = random.Random(SEED)
    frames = [make_frame(rng, i) for i in range(FRAMES)]
    db = canmatrix.formats.loads_flat(dbc_text(frames), "dbc")
    rows = []
    for index, (size, signals) in enumerate(frames):
        frame = db.frame_by_name("F%d" % index)
        assert frame.size == size
        raws = {}
        for s in signals:
            sig = frame.signal_by_name(s["name"])
            assert sig.is_float == bool(s["value_type"])
            if s["value_type"] == 0:
                raw = sig.phys2raw(s["phys"])  # canmatrix's physical -> raw (truncates; exact here)
                assert raw == s["raw"], (s, raw)
                raws[s["name"]] = raw
            else:
                raws[s["name"]] = float(sig.phys2raw(s["phys"]))
        payload = bytes(frame.encode(raws))
        assert len(payload) == size
        decoded = frame.decode(payload)
        for s in signals:
            got = decoded[s["name"]]
            if s["value_type"] == 0:
                assert got.raw_value == s["raw"], (s, got.raw_value)
            phys = got.phys_value
            if s["value_type"] == 0:
                assert phys == s["phys"], (s, phys)
            rows.append(",".join(str(x) for x in [
                index, size, s["name"], s["start"], s["length"],
                "intel" if s["order"] else "motorola", s["signed"],
                ["int", "f32", "f64"][s["value_type"]], s["factor"], s["offset"], s["minimum"],
                s["maximum"], "%x" % s["raw_bits"], phys, payload.hex()]))
    out = pathlib.Path(__file__).resolve().parent / "fixtures" / "canmatrix_reference.csv"
    header = ("# tests/can/make_reference.py (canmatrix %s, seed %d): one signal per row; rows of a "
              "frame share its payload\n" % (getattr(canmatrix, "__version__", "?"), SEED))
    columns = ("frame,payload_length,name,start_bit,length,byte_order,signed,value_type,factor,"
               "offset,minimum,maximum,raw_bits_hex,physical,payload_hex\n")
    out.write_text(header + columns + "\n".join(rows) + "\n")
    print("wrote %d signals in %d frames to %s" % (len(rows), len(frames), out))


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""python-can as an independent CAN peer for the HIL tests (run with /usr/bin/python3).

  python_can_peer.py recv IFACE COUNT TIMEOUT_S   prints "ready" once bound, then one line per
                                                 frame in candump -L form, then "done"
  python_can_peer.py send IFACE FRAME...          sends frames written as cansend does:
                                                 123#DEADBEEF, 1ABCDE0F#00, 123##1AABB (FD+BRS)
"""
import sys
import time

import can


def log_line(iface, msg):
    ident = "%08X" % msg.arbitration_id if msg.is_extended_id else "%03X" % msg.arbitration_id
    data = msg.data.hex().upper()
    if msg.is_fd:
        flags = (1 if msg.bitrate_switch else 0) | (2 if msg.error_state_indicator else 0)
        return "(%.6f) %s %s##%X%s" % (msg.timestamp, iface, ident, flags, data)
    return "(%.6f) %s %s#%s" % (msg.timestamp, iface, ident, data)


def parse_frame(text):
    ident, sep, rest = text.partition("#")
    fd = rest.startswith("#")
    flags = int(rest[1], 16) if fd else 0
    data = bytes.fromhex(rest[2:] if fd else rest)
    return can.Message(arbitration_id=int(ident, 16), is_extended_id=len(ident) == 8,
                       is_fd=fd, bitrate_switch=bool(flags & 1), data=data)


def main(argv):
    if len(argv) < 3 or argv[1] not in ("recv", "send"):
        print(__doc__, file=sys.stderr)
        return 2
    iface = argv[2]
    with can.Bus(interface="socketcan", channel=iface, fd=True) as bus:
        if argv[1] == "send":
            for text in argv[3:]:
                bus.send(parse_frame(text))
            return 0
        count, deadline = int(argv[3]), time.monotonic() + float(argv[4])
        print("ready", flush=True)
        seen = 0
        while seen < count and time.monotonic() < deadline:
            msg = bus.recv(timeout=0.2)
            if msg is not None and not msg.is_error_frame:
                print(log_line(iface, msg), flush=True)
                seen += 1
        print("done", flush=True)
        return 0 if seen == count else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/python3
"""python-can peer of the exported-binding HIL test (run with /usr/bin/python3).

  can_binding_peer.py IFACE TX_COUNT TIMEOUT_S

Knows tests/hil/fixtures/hil_binding.dbc on its own terms: it packs the receive messages bit by
bit, protects BrakeStatus with its own CRC-16/CCITT-FALSE + DataID (AUTOSAR E2E Profile 05) and
computes every expected physical value with plain arithmetic. Prints "ready" once bound, then per
frame sent one line
    frame ID EXT STATUS UPDATED SLOT=VALUE...
(STATUS: the receiver's expected E2E status, "-" without E2E; UPDATED 1 when the slots must take
the values), then "sent", then every frame of the binding's send ids in candump -L form, then
"done". Exit 0 when TX_COUNT such frames arrived.
"""
import sys
import time

import can

from e2e_frames import e2e_p05_protect, put_intel, put_motorola, raw_of, self_check
from python_can_peer import log_line

BRAKE_ID, BRAKE_DATA_ID = 0x100, 0x1234
CHASSIS_ID = 0x18FEF1E5
TX_IDS = {(0x200, False), (0x1ABCDE01, True)}


def brake_frame(counter, pressure, corrupt=False, data_id=BRAKE_DATA_ID):
    """BrakePressure 24|16@1- (0.5,-10); returns (payload, expected physical value)."""
    payload = bytearray(8)
    raw = raw_of(pressure, 0.5, -10, 16, True)
    put_intel(payload, 24, 16, raw)
    payload[7] = 0xA5  # an unbound byte, covered by the CRC
    e2e_p05_protect(payload, counter, data_id)
    if corrupt:
        payload[4] ^= 0x04  # one bit of BrakePressure, after the CRC was computed
    return payload, raw * 0.5 - 10


def chassis_frame(yaw_rate, speed):
    """YawRate 7|16@0- (0.01,0), Speed 84|12@1+ (0.05,2), 16-byte FD frame."""
    payload = bytearray(16)
    yaw_raw = raw_of(yaw_rate, 0.01, 0, 16, True)
    speed_raw = raw_of(speed, 0.05, 2, 12, False)
    put_motorola(payload, 7, 16, yaw_raw)
    put_intel(payload, 84, 12, speed_raw)
    return payload, yaw_raw * 0.01, speed_raw * 0.05 + 2


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    iface, tx_count, timeout_s = argv[1], int(argv[2]), float(argv[3])
    self_check()
    # (counter, pressure, corrupt, data_id, expected status, slots updated)
    brake_plan = [
        (0, 12.5, False, BRAKE_DATA_ID, "OK", 1),
        (1, -250.0, False, BRAKE_DATA_ID, "OK", 1),
        (1, 999.5, False, BRAKE_DATA_ID, "REPEATED", 0),
        (2, 77.0, True, BRAKE_DATA_ID, "ERROR", 0),
        (3, -0.5, False, BRAKE_DATA_ID, "OKSOMELOST", 1),  # counter 2 lost: max delta 2 passes
        (7, 300.0, False, BRAKE_DATA_ID, "WRONGSEQUENCE", 0),  # 3 frames lost
        (8, 42.0, False, BRAKE_DATA_ID, "OK", 1),
        (9, 1000.0, False, 0x1235, "ERROR", 0),  # a frame protected for another DataID
    ]
    with can.Bus(interface="socketcan", channel=iface, fd=True) as bus:
        print("ready", flush=True)
        for counter, pressure, corrupt, data_id, status, updated in brake_plan:
            payload, expected = brake_frame(counter, pressure, corrupt, data_id)
            bus.send(can.Message(arbitration_id=BRAKE_ID, is_extended_id=False, data=payload))
            print("frame %X 0 %s %d 0=%r" % (BRAKE_ID, status, updated, expected), flush=True)
        payload, yaw, speed = chassis_frame(-123.45, 88.85)
        bus.send(can.Message(arbitration_id=CHASSIS_ID, is_extended_id=True, is_fd=True,
                             bitrate_switch=True, data=payload))
        print("frame %X 1 - 1 1=%r 2=%r" % (CHASSIS_ID, yaw, speed), flush=True)
        print("sent", flush=True)
        deadline, seen = time.monotonic() + timeout_s, 0
        while seen < tx_count and time.monotonic() < deadline:
            msg = bus.recv(timeout=0.2)
            if msg is None or msg.is_error_frame:
                continue
            if (msg.arbitration_id, msg.is_extended_id) in TX_IDS:
                print(log_line(iface, msg), flush=True)
                seen += 1
        print("done", flush=True)
        return 0 if seen == tx_count else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))

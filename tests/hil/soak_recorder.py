"""What the soak records (ecu_soak.py): every frame of the given ids on the ECU's bus with its
kernel stamp, in a thread that reads on through the ENETDOWN of a link fault (Recorder), and the
transitions in the ECU's log with their faults as the log words them.
"""
import errno
import re
import socket
import struct
import threading
import time

SO_RCVBUFFORCE, SO_TIMESTAMPNS, SO_RXQ_OVFL = 33, 35, 40  # asm-generic/socket.h
RECORD = struct.Struct("=dIB8s")
TRANSITION = re.compile(r"cycle (\d+): (\w+) -> (\w+) \((.*)\)\s*$")


class Recorder(threading.Thread):
    """Every frame of the given ids on iface, with its kernel stamp (CLOCK_REALTIME, as
    time.time()), and the socket's kernel drop count (SO_RXQ_OVFL)."""

    def __init__(self, iface, ids):
        super().__init__(daemon=True)
        self.sock = socket.socket(socket.PF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
        self.sock.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER,
                             b"".join(struct.pack("=II", i, 0xC00007FF) for i in ids))
        self.sock.setsockopt(socket.SOL_SOCKET, SO_RCVBUFFORCE, 16 << 20)
        self.sock.setsockopt(socket.SOL_SOCKET, SO_TIMESTAMPNS, 1)
        self.sock.setsockopt(socket.SOL_SOCKET, SO_RXQ_OVFL, 1)
        self.sock.bind((iface,))
        self.sock.settimeout(0.2)
        # Packed records (stamp, id, length, 8 data bytes: 21 bytes a frame), so a soak of hours
        # fits in the guest's memory.
        self.packed, self.drops, self.errors, self.netdown, self.stop = bytearray(), 0, [], 0, False

    def frames(self):
        for stamp, can_id, length, data in RECORD.iter_unpack(self.packed):
            yield stamp, can_id, data[:length]

    def run(self):
        space = socket.CMSG_SPACE(16) + socket.CMSG_SPACE(4)
        while True:
            if self.stop:  # the rest of the backlog: Python may trail the bus by seconds
                self.sock.setblocking(False)
            try:
                data, ancillary, _, _ = self.sock.recvmsg(16, space)
            except socket.timeout:
                continue
            except BlockingIOError:
                break
            except OSError as e:
                if e.errno == errno.ENETDOWN:  # once per link fault; the socket reads on
                    self.netdown += 1
                    continue
                self.errors.append(str(e))
                time.sleep(0.01)
                continue
            stamp = time.time()
            for level, kind, value in ancillary:
                if level == socket.SOL_SOCKET and kind == SO_TIMESTAMPNS:
                    sec, nsec = struct.unpack("=qq", value[:16])
                    stamp = sec + nsec * 1e-9
                elif level == socket.SOL_SOCKET and kind == SO_RXQ_OVFL:
                    self.drops = struct.unpack("=I", value[:4])[0]
            can_id, length = struct.unpack("=IB3x", data[:8])
            self.packed += RECORD.pack(stamp, can_id & 0x1FFFFFFF, length, data[8:16])


def fault_names(text):
    """The fault names of a transition as the ECU's log words them, without the input named."""
    return [f for f in re.sub(r" \([^)]*\)", "", text).split(", ") if f]


def parse_transitions(log_path):
    moves = []
    with open(log_path) as f:
        for line in f:
            m = TRANSITION.search(line)
            if m:
                moves.append((int(m.group(1)), m.group(2), m.group(3), m.group(4)))
    return moves

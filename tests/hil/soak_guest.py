"""The soak's plumbing in the guest (ecu_soak.py): the tasks' frames on the two buses, the
kernel's CAN gateway (can-gw) between the plant's bus and the ECU's, the ECU's link set down and
up without a process, the next status frame on a bus, the plant's binding, commands printed as
they run, and what /proc says of a process (its memory, whether it has a socket yet).
"""
import fcntl
import os
import socket
import struct
import subprocess
import time

from ecu_closed_loop import binding_args

# Per task: the sensor message (the trigger), its id and E2E max delta, the status id, dt.
TASKS = {
    "lane-keeping": {"sensors": "LK_Sensors", "rx_id": 0x100, "tx_id": 0x200, "dt": 0.05},
    "double-integrator": {"sensors": "DI_Sensors", "rx_id": 0x101, "tx_id": 0x201, "dt": 0.1},
}
STATUS_ID = 0x700
# Per task: the sensor message's E2E DataID.
E2E_DATA_ID = {"lane-keeping": 0x1100, "double-integrator": 0x2100}
MAX_DELTA = 2  # models/manifest.json: --e2e <Sensors>:<id>:2
# A link fault of up to 2 s drops the frames of about 4 timeout cycles (the plant waits).
ACTUATOR_MAX_DELTA = 32
STATES = {0: "INIT", 1: "WARMUP", 2: "RUN", 3: "DEGRADED", 4: "STOPPED"}
SIOCGIFFLAGS, SIOCSIFFLAGS, IFF_UP = 0x8913, 0x8914, 0x1


def run(command, **kwargs):
    print("+ " + " ".join(command), flush=True)
    return subprocess.run(command, **kwargs)


def set_link(iface, up):
    """ip link set IFACE up/down without starting a process (a process start stalls UML)."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        request = struct.pack("16sH22x", iface.encode(), 0)
        flags = struct.unpack("16sH22x", fcntl.ioctl(s, SIOCGIFFLAGS, request))[1]
        flags = flags | IFF_UP if up else flags & ~IFF_UP
        fcntl.ioctl(s, SIOCSIFFLAGS, struct.pack("16sH22x", iface.encode(), flags))


def read_status(iface, timeout):
    """The next FLIPNET_Status frame on iface (a fresh socket, so nothing stale): its state."""
    s = socket.socket(socket.PF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
    try:
        s.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER,
                     struct.pack("=II", STATUS_ID, 0x7FF))
        s.bind((iface,))
        s.settimeout(timeout)
        frame = s.recv(16)
        return STATES.get(frame[8] & 0x0F, "?")
    except (socket.timeout, OSError):
        return None
    finally:
        s.close()


def wait_for_state(iface, want, timeout, stop=None):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if stop is not None and stop():
            return None
        state = read_status(iface, 0.5)
        if state == want:
            return state
    return None


def vm_status(pid):
    out = {}
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                key, _, value = line.partition(":")
                if key in ("VmRSS", "VmHWM", "VmSize", "VmLck"):
                    out[key] = int(value.split()[0])
    except OSError:
        pass
    return out


class Gateway:
    """can-gw routes between the plant's bus and the ECU's bus (each change one cangw call)."""

    def __init__(self, plant_if, ecu_if, rx_id, tx_ids):
        self.plant_if, self.ecu_if, self.rx_id = plant_if, ecu_if, rx_id
        run(["cangw", "-F"], check=True)
        for tx in tx_ids:
            self.rule("-A", self.ecu_if, self.plant_if, tx)
        self.sensor("-A")

    def rule(self, op, src, dst, can_id, *extra):
        subprocess.run(["cangw", op, "-s", src, "-d", dst, "-e", "-f", "%X:C00007FF" % can_id]
                       + list(extra), check=True)

    def sensor(self, op):
        self.rule(op, self.plant_if, self.ecu_if, self.rx_id)

    def corrupt(self, op):
        # One bit of the first signal's byte (byte 4) after the CRC was computed.
        self.rule(op, self.plant_if, self.ecu_if, self.rx_id, "-m", "XOR:D:0.0.0000000010000000")


def plant_binding(root, task, net):
    """The manifest's binding, with the plant's check of the actuator frames allowing a counter
    step up to ACTUATOR_MAX_DELTA: the ECU's E2E counter counts every frame it encodes, also
    those a link fault dropped, and flipnet-plant stops at the first refused actuator frame."""
    out = binding_args(root, task, net)
    for i, a in enumerate(out):
        if a == "--e2e" and not out[i + 1].startswith(TASKS[task]["sensors"] + ":"):
            out[i + 1] += ":%d" % ACTUATOR_MAX_DELTA
    return out


def has_socket(pid):
    try:
        return any(os.readlink("/proc/%d/fd/%s" % (pid, fd)).startswith("socket:")
                   for fd in os.listdir("/proc/%d/fd" % pid))
    except OSError:
        return False


def load_can_gw():
    if subprocess.run(["sh", "-c", "grep -q '^can_gw ' /proc/modules"]).returncode == 0:
        return True
    if os.environ.get("CAN_BENCH_MODE") == "uml":
        ko = "/usr/lib/uml/modules/%s/kernel/net/can/can-gw.ko" % os.uname().release
        return run(["insmod", ko]).returncode == 0
    return run(["modprobe", "can-gw"]).returncode == 0

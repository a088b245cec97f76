#!/usr/bin/python3
"""Soak of flipnet-ecu against flipnet-plant on the vcan bench, with faults injected at random
(run inside scripts/can-bench.sh; docs/soak.md).

  ecu_soak.py --ecu ECU --plant PLANT --root REPO --work DIR [--task lane-keeping] [--net flipnet]
              [--sim-minutes 10] [--runs 1] [--seed S] [--noise uniform:0.1]
(--seed defaults to $FLIPNET_SOAK_SEED, else one drawn from os.urandom; it is printed.)

Topology (in the guest, as root): the plant on vcan0, the ECU on vcan1, joined by the kernel's CAN
gateway (can-gw): LK_Sensors vcan0 -> vcan1, the ECU's action and status frames vcan1 -> vcan0.
The ECU runs triggered (lock step), so simulated time runs as fast as the two processes answer.
The faults are injected from outside, on the ECU's side of the gateway, never inside either
process:
  silence     the gateway's sensor route deleted (the sensor frames stop reaching the ECU)
  corruption  the sensor route replaced by one that XORs a data bit (E2E CRC no longer matches)
  link        vcan1 down (SIOCSIFFLAGS), then up
  flood_other cangen -g 0 on id 0x555 on vcan1 (SIGCONT/SIGSTOP of a cangen started beforehand)
  flood_own   cangen -g 0 with random data on the ECU's own receive id 0x100 on vcan1
The schedule (kind, duration, gap) comes from random.Random(seed); the seed is printed. A recorder
socket on vcan1 keeps every sensor-id and status frame with its kernel stamp for the accounting;
the ECU's log holds every transition with its faults.
Exit 0 when every check holds; each failed check is printed.
"""
import argparse
import bisect
import errno
import fcntl
import json
import os
import random
import re
import shlex
import signal
import socket
import struct
import subprocess
import sys
import threading
import time

from e2e_frames import e2e_p05_crc_ok
from ecu_peer import EVENTUALLY_S, TIMING_FAULTS, check, failures, p05_rejections
from ecu_closed_loop import binding_args

# Per task: the sensor message (the trigger), its id and E2E max delta, the status id, dt.
TASKS = {
    "lane-keeping": {"sensors": "LK_Sensors", "rx_id": 0x100, "tx_id": 0x200, "dt": 0.05},
    "double-integrator": {"sensors": "DI_Sensors", "rx_id": 0x101, "tx_id": 0x201, "dt": 0.1},
}
STATUS_ID = 0x700
MAX_DELTA = 2  # models/manifest.json: --e2e <Sensors>:<id>:2
# A link fault of up to 2 s drops the frames of about 4 timeout cycles (the plant waits).
ACTUATOR_MAX_DELTA = 32
STATES = {0: "INIT", 1: "WARMUP", 2: "RUN", 3: "DEGRADED", 4: "STOPPED"}
# ECU timing. The trigger timeout (period) is longer than the stale limit, so every timeout cycle
# has a stale input and is a fault: no cycle in RUN sends the safe action except a deadline miss.
# Both lie far above the guest stalls (40-50 ms in CI, over 100 ms on a loaded host), which would
# otherwise end a lock-step exchange in a timeout cycle that no fault caused; a stall past them
# (up to 1.5 s seen) gives a stale timeout cycle, a timing fault, which the per-fault checks below
# tell from the fault's own kind. The deadline, 100 ms from the
# trigger frame's arrival: each miss is accounted for exactly; the miss limit is out of reach, so
# that misses never turn the state.
PERIOD_US = 500000
STALE_MS = 400
DEADLINE_US = 100000
MISS_LIMIT = 100000
E2E_FAULT_LIMIT = 1  # one rejected sensor frame is a fault: E2E shows at the first faulty cycle
OBS_LEN, RECOVER_CYCLES = 16, 10  # the shipped FlipNet's window; --recover-cycles default
# The bound on RUN again after a fault ends, judged per fault. Recovery needs max(recover, obs_len)
# = 16 fault-free triggered cycles, plus at most two timeout cycles (the plant may be waiting for
# one when the fault ends, and the first sensor frame after a gap is an E2E WRONGSEQUENCE), plus
# the port's link probe (20 ms) after a link fault. The cycles count from the later of the fault's
# end and the last cycle with a timing fault in the recovery (a deadline miss, or a stale input
# when a guest stall outlasted the trigger timeout): each starts the fault-free count again.
# The wall time (the gateway command that ends the fault, a process start of 0.1-0.5 s in UML,
# and guest stalls of up to 1.5 s) is printed; it must stay within EVENTUALLY_S.
RECOVERY_CYCLES_BOUND = OBS_LEN + 6
RECOVERY_S_BOUND = EVENTUALLY_S
NEAR_END_S = 2.5  # a fault that ends this close to the plant's last step is not judged
KINDS = ("silence", "corruption", "link", "flood_other", "flood_own")
EXPECTED = {"silence": "stale input", "corruption": "E2E failure", "link": "link down",
            "flood_own": "E2E failure"}
# Silence, corruption and link faults outlast the trigger timeout, so a cycle sees them.
DURATION_S = {"silence": (0.8, 2.0), "corruption": (0.8, 2.0), "link": (0.8, 2.0),
              "flood_other": (0.5, 1.5), "flood_own": (0.5, 1.5)}
GAP_S = (0.5, 1.5)  # RUN between faults, after the ECU is back in RUN
SIOCGIFFLAGS, SIOCSIFFLAGS, IFF_UP = 0x8913, 0x8914, 0x1
SO_RCVBUFFORCE, SO_TIMESTAMPNS, SO_RXQ_OVFL = 33, 35, 40  # asm-generic/socket.h
RECORD = struct.Struct("=dIB8s")
TRANSITION = re.compile(r"cycle (\d+): (\w+) -> (\w+) \((.*)\)\s*$")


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


def schedule(rng):
    """Endless: rounds of the five kinds in a random order, each with a duration and a gap."""
    while True:
        kinds = list(KINDS)
        rng.shuffle(kinds)
        for kind in kinds:
            yield kind, round(rng.uniform(*DURATION_S[kind]), 3), round(rng.uniform(*GAP_S), 3)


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


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ecu", required=True)
    parser.add_argument("--plant", required=True)
    parser.add_argument("--root", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--task", default="lane-keeping", choices=sorted(TASKS))
    parser.add_argument("--net", default="flipnet")
    parser.add_argument("--sim-minutes", type=float, default=10.0,
                        help="simulated time of the plant (runs x steps x dt), default 10")
    parser.add_argument("--runs", type=int, default=1, help="plant runs the time is split into")
    parser.add_argument("--seed", type=int, default=os.environ.get("FLIPNET_SOAK_SEED"),
                        help="fault schedule seed (default: $FLIPNET_SOAK_SEED, else drawn; "
                        "printed either way)")
    parser.add_argument("--noise", default="uniform:0.1")
    parser.add_argument("--ecu-wrapper", default="",
                        help="a command the ECU runs under, e.g. 'valgrind --leak-check=full "
                        "--errors-for-leak-kinds=definite,indirect --error-exitcode=99': its "
                        "exit status is judged, VmRSS is then only reported")
    parser.add_argument("--plant-if", default=os.environ.get("CAN_BENCH_FD_IF", "vcan0"))
    parser.add_argument("--ecu-if", default=os.environ.get("CAN_BENCH_CLASSIC_IF", "vcan1"))
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    task = TASKS[args.task]
    seed = args.seed if args.seed is not None else int.from_bytes(os.urandom(4), "little")
    print("soak: fault schedule seed %d (--seed %d repeats the schedule)" % (seed, seed),
          flush=True)
    rng = random.Random(seed)
    faults_iter = schedule(rng)
    stop_signal = rng.choice([signal.SIGTERM, signal.SIGINT])
    steps = max(2, int(round(args.sim_minutes * 60 / task["dt"] / args.runs)))
    sim_s = args.runs * steps * task["dt"]
    print("soak: %s/%s, %d run(s) x %d steps x %.2f s = %.1f s simulated"
          % (args.task, args.net, args.runs, steps, task["dt"], sim_s), flush=True)
    wall_start = time.monotonic()

    check(load_can_gw(), "the CAN gateway (can-gw) is loaded")
    gateway = Gateway(args.plant_if, args.ecu_if, task["rx_id"], [task["tx_id"], STATUS_ID])
    # The floods: started now, before the ECU (a process start stalls the guest), and stopped at
    # once; each flood window is a SIGCONT ... SIGSTOP of its cangen.
    floods = {
        "flood_other": ["cangen", args.ecu_if, "-g", "0", "-I", "555", "-L", "8", "-D", "i",
                        "-p", "1"],
        "flood_own": ["cangen", args.ecu_if, "-g", "0", "-I", "%X" % task["rx_id"], "-L", "8",
                      "-D", "r", "-p", "1"],
    }
    flood_procs, respawned, poisoned = {}, [0], set()

    def spawn_floods(kinds):
        """Each cangen runs until it has its socket (a process start in a loaded UML guest can
        take a second), then stops until its window."""
        for kind in kinds:
            flood_procs[kind] = subprocess.Popen(floods[kind], stdout=subprocess.DEVNULL,
                                                 stderr=subprocess.DEVNULL)
        for kind in kinds:
            end = time.monotonic() + 5.0
            while time.monotonic() < end and not has_socket(flood_procs[kind].pid):
                time.sleep(0.02)
            time.sleep(0.05)
            flood_procs[kind].send_signal(signal.SIGSTOP)

    spawn_floods(list(floods))
    # The record of the ECU's bus. candump ends on the ENETDOWN a link fault gives its socket, so
    # the recorder is a socket of ours that reads on through it.
    recorder = Recorder(args.ecu_if, [task["rx_id"], STATUS_ID])
    recorder.start()
    time.sleep(0.2)

    model = os.path.join(args.root, "models", args.task, args.net + ".flip")
    ecu_log = os.path.join(args.work, "soak_ecu.log")
    ecu_json = os.path.join(args.work, "soak_ecu.json")
    ecu_cmd = shlex.split(args.ecu_wrapper) + [
        args.ecu, "--model", model, "--can", args.ecu_if, "--status-id", "0x700", "--trigger",
        task["sensors"], "--period-us", str(PERIOD_US), "--deadline-us", str(DEADLINE_US),
        "--miss-limit", str(MISS_LIMIT), "--stale-ms", str(STALE_MS), "--e2e-fault-limit",
        str(E2E_FAULT_LIMIT), "--rt-priority", "80", "--stats-json", ecu_json, "--force"]
    print("+ " + " ".join(ecu_cmd), flush=True)
    ecu = subprocess.Popen(ecu_cmd, stdout=open(ecu_log, "w"), stderr=subprocess.STDOUT)
    slow = 6.0 if args.ecu_wrapper else 1.0  # valgrind starts and ends the ECU slowly
    check(read_status(args.ecu_if, EVENTUALLY_S * slow) is not None,
          "the ECU's status frames are on its bus")

    plant_json = os.path.join(args.work, "soak_plant.json")
    plant_cmd = [args.plant, "--plant", args.task, "--can", args.plant_if, "--status",
                 "FLIPNET_Status", "--noise", args.noise, "--seed", "1", "--runs", str(args.runs),
                 "--steps", str(steps), "--reply-timeout-ms", "60000", "--ready-timeout-s", "60",
                 "--json", plant_json, "--force"] + plant_binding(args.root, args.task, args.net)
    print("+ " + " ".join(plant_cmd), flush=True)
    plant_log = os.path.join(args.work, "soak_plant.log")
    plant = subprocess.Popen(plant_cmd, stdout=open(plant_log, "w"), stderr=subprocess.STDOUT)
    plant_done = lambda: plant.poll() is not None
    check(wait_for_state(args.ecu_if, "RUN", EVENTUALLY_S * slow, plant_done) == "RUN",
          "RUN with the plant")

    # Progress of the plant, from the kernel's counter of its bus: one sensor frame plus the two
    # routed ECU frames per exchange (an estimate, used only to stop injecting near the end).
    tx_counter = "/sys/class/net/%s/statistics/tx_packets" % args.plant_if

    def exchanges():
        with open(tx_counter) as f:
            return int(f.read()) // 3

    def ecu_bus_frames():
        with open("/sys/class/net/%s/statistics/tx_packets" % args.ecu_if) as f:
            return int(f.read())

    base = exchanges()
    run_start = time.monotonic()
    total = args.runs * steps
    injected = []  # dicts: kind, duration, start, end (CLOCK_REALTIME), step estimate, note
    rss = [(0, vm_status(ecu.pid))]
    plant_vm = [{}]
    while not plant_done():
        kind, duration, gap = next(faults_iter)
        # A link fault leaves ENETDOWN pending on a stopped cangen's socket, and cangen exits on
        # it at its next write: a new one, before the window opens.
        if kind in floods and (kind in poisoned or flood_procs[kind].poll() is not None):
            poisoned.discard(kind)
            spawn_floods([kind])
            respawned[0] += 1
        end_gap = time.monotonic() + gap
        while time.monotonic() < end_gap and not plant_done():
            time.sleep(0.05)
        if plant_done():
            break
        if read_status(args.ecu_if, 2.0) != "RUN":
            if wait_for_state(args.ecu_if, "RUN", EVENTUALLY_S, plant_done) != "RUN":
                check(plant_done(), "RUN before fault %d" % (len(injected) + 1))
                break
        # Near the end, no new fault: its window and recovery must lie inside the plant's run.
        done = exchanges() - base
        if total - done < done / (time.monotonic() - run_start) * (duration + 5.0):
            break
        rss.append((len(injected), vm_status(ecu.pid)))
        plant_vm[0] = vm_status(plant.pid) or plant_vm[0]
        record = {"kind": kind, "duration": duration, "step": exchanges() - base,
                  "start": time.time(), "bus_frames": -ecu_bus_frames()}
        if kind == "silence":
            gateway.sensor("-D")
        elif kind == "corruption":
            gateway.corrupt("-A")  # both routes for a moment: each frame clean and corrupted
            gateway.sensor("-D")
        elif kind == "link":
            set_link(args.ecu_if, False)
        else:
            flood_procs[kind].send_signal(signal.SIGCONT)
        time.sleep(duration)
        if kind == "silence":
            gateway.sensor("-A")
        elif kind == "corruption":
            gateway.sensor("-A")
            gateway.corrupt("-D")
        elif kind == "link":
            set_link(args.ecu_if, True)
            poisoned.update(floods)
        else:
            flood_procs[kind].send_signal(signal.SIGSTOP)
        record["end"] = time.time()
        record["bus_frames"] += ecu_bus_frames()
        injected.append(record)
        print("soak: fault %d %s %.3f s at exchange ~%d" % (len(injected), kind, duration,
                                                            record["step"]), flush=True)
        if wait_for_state(args.ecu_if, "RUN", EVENTUALLY_S, plant_done) is None and not plant_done():
            check(False, "RUN again within %.0f s after fault %d (%s)"
                  % (EVENTUALLY_S, len(injected), kind))
            break
    rss.append((len(injected), vm_status(ecu.pid)))
    plant_vm[0] = vm_status(plant.pid) or plant_vm[0]
    print("soak: plant VmRSS %s kB, VmHWM %s kB at the last fault" % (
        plant_vm[0].get("VmRSS"), plant_vm[0].get("VmHWM")), flush=True)
    try:
        plant_code = plant.wait(timeout=max(60, 0.1 * total))
    except subprocess.TimeoutExpired:
        plant.kill()
        plant_code = plant.wait()
    rss.append(("end", vm_status(ecu.pid)))
    time.sleep(0.3)
    print("soak: stopping the ECU with %s" % signal.Signals(stop_signal).name, flush=True)
    ecu.send_signal(stop_signal)
    try:
        ecu_code = ecu.wait(timeout=10 * slow)
    except subprocess.TimeoutExpired:
        ecu.kill()
        ecu_code = ecu.wait()
    time.sleep(0.3)
    recorder.stop = True
    recorder.join()
    with open(os.path.join(args.work, "soak_bus.log"), "w") as f:  # candump -L format
        for stamp, can_id, data in recorder.frames():
            f.write("(%.6f) %s %03X#%s\n" % (stamp, args.ecu_if, can_id, data.hex().upper()))
    with open(os.path.join(args.work, "soak_faults.json"), "w") as f:
        json.dump({"seed": seed, "faults": injected}, f, indent=1)
    for p in flood_procs.values():
        p.kill()
        p.wait()
    print("soak: cangen started again %d times (after a link fault)"
          % respawned[0], flush=True)
    run(["cangw", "-F"])
    wall_s = time.monotonic() - wall_start
    with open(plant_log) as f:
        print(f.read(), end="")
    with open(ecu_log) as f:
        ecu_text = f.read()
    print("\n".join(l for l in ecu_text.splitlines() if "->" not in l), flush=True)

    check(plant_code == 0, "flipnet-plant exit status %d" % plant_code)
    check(ecu_code == 0, "flipnet-ecu exit status %d after %s"
          % (ecu_code, signal.Signals(stop_signal).name))
    if not os.path.exists(ecu_json):
        check(False, "the ECU wrote its summary")
        return finish(wall_s)
    s = json.load(open(ecu_json))
    # Injection stops when the plant's remaining steps would not cover the next fault and its
    # recovery: a fast guest can run a short soak to its end before the first one.
    check(len(injected) >= 1, "faults injected: %d (a soak without one proves only the run)"
          % len(injected))
    verify(args, task, s, injected, recorder, parse_transitions(ecu_log), rss,
           plant_json if plant_code == 0 else None, sim_s)
    return finish(wall_s, sim_s, len(injected))


def finish(wall_s, sim_s=0.0, faults=0):
    print("soak: this script's VmHWM %s kB (the recorder keeps every frame, 21 bytes each)"
          % vm_status(os.getpid()).get("VmHWM"))
    print("soak: %.1f s wall, %.1f s simulated, %d faults: %s"
          % (wall_s, sim_s, faults, "PASS" if not failures else "FAIL (%d)" % len(failures)),
          flush=True)
    return 1 if failures else 0


def verify(args, task, s, injected, recorder, moves, rss, plant_json, sim_s):
    cycles = s["cycles"]
    state_cycles = s["cycles_in_state"]
    fr = s["frames"]
    # --- the summary's own identities --------------------------------------------------------
    check(cycles == s["policy_cycles"] + s["safe_cycles"],
          "cycles %d = policy_cycles %d + safe_cycles %d"
          % (cycles, s["policy_cycles"], s["safe_cycles"]))
    check(cycles == sum(state_cycles[k] for k in ("INIT", "WARMUP", "RUN", "DEGRADED")),
          "cycles = cycles_in_state INIT %d + WARMUP %d + RUN %d + DEGRADED %d"
          % tuple(state_cycles[k] for k in ("INIT", "WARMUP", "RUN", "DEGRADED")))
    check(abs(sum(s["time_in_state_s"].values()) - s["duration_s"]) < 0.01,
          "time in state adds up to duration_s %.2f s" % s["duration_s"])
    check(fr["received"] == fr["accepted"] + fr["e2e_rejected"] + fr["not_bound"]
          + fr["wrong_format"], "frames received %d = accepted %d + E2E rejected %d + not bound "
          "%d + wrong format %d" % (fr["received"], fr["accepted"], fr["e2e_rejected"],
                                    fr["not_bound"], fr["wrong_format"]))
    # Each cycle sends one action frame and one status frame; shutdown sends both once more.
    check(fr["sent"] + fr["dropped"] == 2 * (cycles + 1),
          "frames sent %d + dropped %d = 2 x (cycles + 1) = %d"
          % (fr["sent"], fr["dropped"], 2 * (cycles + 1)))
    # Lock step: the plant has one sensor frame outstanding, so every accepted frame triggers
    # one cycle and every other cycle is a timeout cycle.
    check(cycles - s["timeout_cycles"] == fr["accepted"],
          "triggered cycles (cycles - timeout_cycles %d) = accepted sensor frames %d"
          % (s["timeout_cycles"], fr["accepted"]))
    check(fr["not_bound"] == 0 and s["events_dropped"] == 0,
          "no foreign frame in the ECU's socket (the flood on 0x555 included), no event lost")
    # The kernel drops a frame when the ECU's socket queue is full, and counts it (SO_RXQ_OVFL).
    # The ECU drains as fast as the own-id flood comes, but not under valgrind: there drops are
    # allowed, and every count below holds with them accounted.
    drops = fr["kernel_rx_drops"]
    if args.ecu_wrapper:
        print("soak: kernel drops on the ECU's socket under the wrapper: %d (counted, allowed)"
              % drops, flush=True)
    else:
        check(drops == 0, "no kernel drop on the ECU's socket (%d)" % drops)
    check(s["invalid_input_cycles"] == 0 and s["non_finite_outputs"] == 0 and
          s["bus_off_cycles"] == 0, "no invalid input, non-finite output or bus-off")
    check(s["final_state"] == "STOPPED" and s["stopped_by"] == "signal",
          "final state %s, stopped by %s" % (s["final_state"], s["stopped_by"]))

    # --- the bus (the recorder on the ECU's interface) against the summary ------------------------
    check(recorder.drops == 0 and not recorder.errors,
          "the recorder lost no frame (kernel drops %d, %d read errors other than ENETDOWN; "
          "%d ENETDOWN)" % (recorder.drops, len(recorder.errors), recorder.netdown))
    status = [(t, d) for t, i, d in recorder.frames() if i == STATUS_ID]
    sensors = [(t, d) for t, i, d in recorder.frames() if i == task["rx_id"]]
    # The status frame's alive counter steps by one per cycle, also for a frame the link did
    # not let out, so a gap is a cycle whose frames were dropped (link down).
    index, by_cycle, gaps = -1, {}, 0
    for t, d in status:
        step = ((d[1] - index) % 256) if index >= 0 else d[1] + 1
        if step == 0:
            step = 256
        gaps += step - 1
        index += step
        by_cycle[index] = (t, d)
    last_t, last = status[-1] if status else (0, bytes(8))
    check(bool(status) and last[0] & 0x0F == 4 and index == cycles,
          "the last status frame on the bus is STOPPED, cycle index %d = cycles %d"
          % (index, cycles))
    check(len(status) + gaps == cycles + 1 and 2 * gaps == fr["dropped"],
          "status frames on the bus %d + cycles missing from the bus %d = cycles + 1; frames "
          "dropped %d = 2 x missing" % (len(status), gaps, fr["dropped"]))
    bus_states = {k: 0 for k in STATES.values()}
    run_missed, prev_miss, miss_step, prev_stale, stale_step = 0, 0, set(), 0, set()
    for k in range(cycles):
        if k in by_cycle:
            d = by_cycle[k][1]
            state = STATES[d[0] & 0x0F]
            bus_states[state] += 1
            miss = d[2] | d[3] << 8
            if miss > prev_miss:
                miss_step.add(k)
                run_missed += 1 if state == "RUN" else 0
            prev_miss = miss
            stale = d[4] | d[5] << 8
            if stale > prev_stale:
                stale_step.add(k)
            prev_stale = stale
    for name in ("INIT", "WARMUP", "RUN"):
        check(bus_states[name] == state_cycles[name], "%s cycles: %d status frames on the bus, "
              "%d in the summary" % (name, bus_states[name], state_cycles[name]))
    check(bus_states["DEGRADED"] + gaps == state_cycles["DEGRADED"],
          "DEGRADED cycles: %d status frames + %d cycles with the link down = %d in the summary"
          % (bus_states["DEGRADED"], gaps, state_cycles["DEGRADED"]))
    # Where the safe action went out: every cycle outside RUN, and a RUN cycle only for a single
    # deadline miss (a timeout cycle in RUN cannot happen: it comes PERIOD_US after the last
    # sensor frame, past STALE_MS, so its input is stale and the cycle is a fault).
    outside = state_cycles["INIT"] + state_cycles["WARMUP"] + state_cycles["DEGRADED"]
    check(s["safe_cycles"] == outside + run_missed and
          s["policy_cycles"] == state_cycles["RUN"] - run_missed,
          "safe_cycles %d = INIT + WARMUP + DEGRADED %d + RUN cycles with a deadline miss %d; "
          "policy_cycles = RUN %d - %d" % (s["safe_cycles"], outside, run_missed,
                                           state_cycles["RUN"], run_missed))
    check((last[2] | last[3] << 8) == min(65535, s["deadline_misses"]) and
          (last[4] | last[5] << 8) == min(65535, s["stale_cycles"]),
          "the last status frame's deadline misses %d and stale cycles %d equal the summary's"
          % (s["deadline_misses"], s["stale_cycles"]))
    # Every sensor-id frame on the ECU's bus (the plant's, corrupted ones, the own-id flood),
    # checked by E2E Profile 05 on the peer's own terms.
    log = []
    for _, d in sensors:
        log.append((d[2], e2e_p05_crc_ok(d, E2E_DATA_ID[args.task])))
    expected_rejections = p05_rejections(log, MAX_DELTA)
    check(fr["received"] + drops == len(sensors) and
          fr["accepted"] == fr["received"] - fr["e2e_rejected"],
          "sensor-id frames on the bus %d = received %d + kernel drops %d; accepted = received - "
          "E2E rejected" % (len(sensors), fr["received"], drops))
    # A dropped frame the peer's check saw and the ECU's did not moves the ECU's count by -2 to
    # +1: its own verdict goes, and so may the next good frame's (its counter step changes).
    low, high = expected_rejections - 2 * drops, expected_rejections + drops
    check(low <= fr["e2e_rejected"] <= high,
          "E2E rejections %d, the peer's own check of the same frames %d%s"
          % (fr["e2e_rejected"], expected_rejections,
             " (%d to %d with the %d drops)" % (low, high, drops) if drops else ""))
    # Timeout cycles: no sensor frame accepted in the period; all of them stale (see above).
    check(s["timeout_cycles"] <= s["stale_cycles"] + state_cycles["INIT"],
          "timeout cycles %d are stale cycles %d (or INIT)" % (s["timeout_cycles"],
                                                               s["stale_cycles"]))

    # --- each fault: seen as its kind, RUN again within the bound --------------------------
    check(s["transition_count"] == len(moves) and
          [(t["cycle"], t["from"], t["to"]) for t in s["transitions"]] ==
          [(c, a, b) for c, a, b, _ in moves[:64]],
          "the log holds all %d transitions; the summary's first %d agree"
          % (s["transition_count"], len(s["transitions"])))

    present = sorted(by_cycle)

    def span_of(cycle):
        """The bus time of a cycle: its status frame's stamp, or for a cycle whose frames the
        link dropped, the stamps of the status frames before and after it."""
        if cycle in by_cycle:
            return by_cycle[cycle][0], by_cycle[cycle][0]
        i = bisect.bisect_left(present, cycle)
        return (by_cycle[present[i - 1]][0] if i > 0 else 0.0,
                by_cycle[present[i]][0] if i < len(present) else last_t)

    timed = [span_of(c) + (c, a, b, f) for c, a, b, f in moves]
    good_times = [t for t, d in sensors if e2e_p05_crc_ok(d, E2E_DATA_ID[args.task])]
    plant_end = good_times[-1] if good_times else 0.0
    sensor_times = [t for t, _ in sensors]
    status_times = [t for t, _ in status]
    kinds_seen, worst, unjudged = {}, {}, {}
    first_transition_fault = len(injected)
    for n, fault in enumerate(injected, 1):
        start, end = fault["start"], fault["end"]
        kind = fault["kind"]
        inside = [m for m in timed if m[1] >= start and m[0] <= end + 0.05]
        down = [m for m in inside if m[3] == "RUN"]
        after = [m for m in timed if m[0] > end and m[4] == "RUN"]
        at = bisect.bisect_left(good_times, start)  # plant exchanges before it
        label = "fault %d %s (%.2f s, at %.0f s simulated)" % (n, kind, fault["duration"],
                                                            at * task["dt"])
        if end + NEAR_END_S > plant_end:
            print("soak: %s not judged: the plant's run ended within %.1f s of it"
                  % (label, NEAR_END_S))
            continue
        lo, hi = (bisect.bisect_left(sensor_times, x) for x in (start, end))
        if kind in ("flood_other", "flood_own"):
            # The stimulus happened when the flood outnumbered the plant's own sensor frames on
            # the ECU's bus in the same window: a host that starves the guest slows cangen and
            # the lock step alike, where a fixed rate would not hold (a window the guest slept
            # through carries neither, and is not judged).
            good = sum(1 for _, d in sensors[lo:hi] if e2e_p05_crc_ok(d, E2E_DATA_ID[args.task]))
            if kind == "flood_other":
                # Frames on the ECU's bus in the window less the lock step's (sensor, action and
                # status frame per cycle): cangen's.
                slo, shi = (bisect.bisect_left(status_times, x) for x in (start, end))
                flood = fault["bus_frames"] - (hi - lo) - 2 * (shi - slo)
                what = "frames on 0x555"
            else:
                flood = hi - lo - good
                what = "junk frames on the ECU's receive id, each an E2E rejection (the total above)"
            if flood <= 0 and good == 0:
                unjudged[kind] = unjudged.get(kind, 0) + 1
                print("soak: %s not judged: no frame on the ECU's bus in the window (a guest "
                      "stall)" % label)
                continue
            check(flood > good, "%s: %d %s outnumber the %d sensor frames of the plant in the "
                  "window (%.0f frames/s)" % (label, flood, what, good, flood / (end - start)))
        # A transition for timing faults alone (a guest stall past the trigger timeout, or a
        # flood that starved the plant) is not the fault's doing: accepted, and the fault's own
        # kind not judged (it shows as a transition only from RUN). A fault of another kind is
        # never accepted.
        timing_only = bool(down) and set(fault_names(down[0][5])) <= TIMING_FAULTS
        if kind == "flood_other":
            check(not down or timing_only, "%s: RUN throughout%s" % (
                label, "" if not down else ", or DEGRADED for timing faults only: " + down[0][5]))
            kinds_seen[kind] = kinds_seen.get(kind, 0) + 1
            continue
        if kind == "flood_own":
            if not down:
                print("ok:   %s: RUN throughout (no cycle drained a junk frame after its sensor "
                      "frame)" % label)
                kinds_seen[kind] = kinds_seen.get(kind, 0) + 1
                continue
        if down:
            first_transition_fault = min(first_transition_fault, n)
        faults_text = down[0][5] if down else ""
        seen = bool(down) and EXPECTED[kind] in faults_text
        if kind == "corruption" and down and not seen:
            # The corruption reaches the ECU with the first corrupted frame that has no clean
            # twin (while both routes stand, each frame comes twice). A loaded guest can starve
            # the plant through the cangw start, so a timeout cycle may come first: stale input,
            # before any corrupted frame. That fault is not the corruption's; not judged.
            window = sensors[lo:hi]
            clean = {d[2] for _, d in window if e2e_p05_crc_ok(d, E2E_DATA_ID[args.task])}
            first_bad = next((tm for tm, d in window if d[2] not in clean and
                              not e2e_p05_crc_ok(d, E2E_DATA_ID[args.task])), end)
            if down[0][1] < first_bad:
                unjudged[kind] = unjudged.get(kind, 0) + 1
                print("soak: %s: kind not judged: DEGRADED for %s %.3f s before the first "
                      "corrupted frame reached the ECU" % (label, faults_text,
                                                           first_bad - down[0][1]))
                seen = None
        elif kind in ("link", "flood_own") and down and not seen and timing_only:
            unjudged[kind] = unjudged.get(kind, 0) + 1
            print("soak: %s: kind not judged: DEGRADED first for timing faults only: %s"
                  % (label, faults_text))
            seen = None
        if kind == "silence":
            seen = seen and "E2E" not in faults_text and "link" not in faults_text
        if seen is not None:
            check(seen, "%s: RUN -> DEGRADED for %s: %s" % (label, EXPECTED[kind],
                                                            faults_text or "no transition"))
        if seen:
            kinds_seen[kind] = kinds_seen.get(kind, 0) + 1
        back = after[0] if after else None
        before_end = [m for m in timed if m[0] <= end]
        if before_end and before_end[-1][4] == "RUN" and down:
            back = None  # RUN again before the fault ended
            print("ok:   %s: RUN again before it ended" % label)
            continue
        lo_cycle = inside[0][2] if inside else 0
        if back is None:
            check(False, "%s: RUN again" % label)
            continue
        first_after = next((c for c in present[bisect.bisect_left(present, lo_cycle):]
                            if by_cycle[c][0] > end), back[2])
        # A deadline miss (a guest stall over 100 ms), or a stale input after the fault ended (a
        # timeout cycle: the fault's last, or a guest stall's), is a fault of its own and starts
        # the fault-free count again: the cycle bound counts from the last one.
        timing = [c for c in present[bisect.bisect_left(present, first_after):
                                     bisect.bisect_right(present, back[2])]
                  if c in miss_step or (c in stale_step and c < back[2])]
        if timing:
            print("soak: %s: the last cycle with a timing fault in the recovery: %d (%s)"
                  % (label, timing[-1], "deadline miss" if timing[-1] in miss_step
                     else "stale input"))
        n_cycles = back[2] - max([first_after] + [c + 1 for c in timing]) + 1
        seconds = back[0] - end
        worst[kind] = max(worst.get(kind, (0, 0)), (seconds, n_cycles))
        check(n_cycles <= RECOVERY_CYCLES_BOUND and seconds <= RECOVERY_S_BOUND,
              "%s: RUN again %.3f s / %d cycles after it ended (bound %d cycles; %.0f s)"
              % (label, seconds, n_cycles, RECOVERY_CYCLES_BOUND, RECOVERY_S_BOUND))
    for kind in KINDS:
        n_kind = sum(1 for f in injected if f["kind"] == kind)
        if n_kind:
            print("soak: %s injected %d, seen %d, not judged %d, worst recovery %s" % (
                kind, n_kind, kinds_seen.get(kind, 0), unjudged.get(kind, 0),
                "%.3f s / %d cycles" % worst[kind] if kind in worst else "-"))
            check(2 * unjudged.get(kind, 0) <= n_kind, "%s: at most half not judged" % kind)
    if any(f["kind"] == "silence" for f in injected):
        check(s["stale_cycles"] > 0, "stale cycles %d" % s["stale_cycles"])
    if any(f["kind"] == "corruption" for f in injected):
        check(s["e2e_fault_cycles"] > 0, "E2E fault cycles %d" % s["e2e_fault_cycles"])
    if any(f["kind"] == "link" for f in injected):
        n_link = sum(1 for f in injected if f["kind"] == "link")
        check(s["link_down_cycles"] > 0 and fr["link_down_events"] == n_link and
              fr["link_up_events"] == n_link, "link down cycles %d, link down/up events %d/%d for "
              "%d link faults" % (s["link_down_cycles"], fr["link_down_events"],
                                  fr["link_up_events"], n_link))

    # --- leaks: the ECU allocates only at init; mlockall keeps every page it maps resident --
    # The reporter thread (not the loop) builds the text of a fault with std::string; its first
    # allocation gives that thread its malloc arena (132 kB, locked by MCL_FUTURE). From the
    # first fault that made a transition on, the figure must not move.
    samples = [(k, v.get("VmRSS"), v.get("VmHWM")) for k, v in rss if v.get("VmRSS")]
    print("soak: ECU VmRSS (kB) before fault n: " +
          ", ".join("%s:%d" % (k if k == "end" else k + 1, r) for k, r, _ in samples))
    steady = [x for x in samples if x[0] == "end" or x[0] >= first_transition_fault]
    if len(steady) >= 2 and not args.ecu_wrapper:
        value = steady[0][1]
        check(all(r == value for _, r, _ in steady) and steady[-1][2] == value,
              "the ECU's VmRSS stayed %d kB from fault %d to the end, %d samples (VmHWM %d kB; "
              "%d kB before the first fault)" % (value, first_transition_fault, len(steady),
                                                steady[-1][2], samples[0][1]))
    rt = s["realtime"]
    check(rt["memory_locked"], "memory locked (mlockall)")
    # Reported, not judged: a minor fault is no leak (VmRSS above is the leak check).
    print("soak: page faults in the loop thread after warm-up: %d"
          % rt["page_faults_after_warmup"])

    # --- the plant ----------------------------------------------------------------------------
    if plant_json:
        p = json.load(open(plant_json))
        bus = p["bus"]
        print("soak: plant: cost %.5f, action fluctuation %.5f, non-RUN cycles in runs %d, "
              "warm-up cycles %s, actuator E2E rejections %d"
              % (p["cost"], p["action_fluctuation"], bus["non_run_cycles"],
                 [r["warmup_cycles"] for r in bus["runs"]], bus["actuator_e2e_rejections"]))
    print("soak: ECU: %d cycles (%d policy, %d safe), RUN %d, DEGRADED %d, timeout %d, "
          "misses %d, stale %d, E2E fault %d, link down %d, E2E rejections %d, transitions %d"
          % (cycles, s["policy_cycles"], s["safe_cycles"], state_cycles["RUN"],
             state_cycles["DEGRADED"], s["timeout_cycles"], s["deadline_misses"],
             s["stale_cycles"], s["e2e_fault_cycles"], s["link_down_cycles"], fr["e2e_rejected"],
             s["transition_count"]), flush=True)


E2E_DATA_ID = {"lane-keeping": 0x1100, "double-integrator": 0x2100}

if __name__ == "__main__":
    sys.exit(main())

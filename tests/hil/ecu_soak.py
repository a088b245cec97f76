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
Exit 0 when every check holds; each failed check is printed. The guest's plumbing is in
soak_guest.py, the record in soak_recorder.py, the kinds and their schedule in soak_faults.py, the
checks in soak_verdict.py and soak_fault_verdict.py.
"""
import argparse
import json
import os
import random
import shlex
import signal
import subprocess
import sys
import time

from ecu_peer import EVENTUALLY_S, check
from soak_faults import schedule
from soak_guest import (STATUS_ID, TASKS, Gateway, has_socket, load_can_gw, plant_binding,
                        read_status, run, set_link, vm_status, wait_for_state)
from soak_recorder import Recorder, parse_transitions
from soak_verdict import finish, verify

# ECU timing. The trigger timeout (period) is longer than the stale limit, so every timeout cycle
# has a stale input and is a fault: no cycle in RUN sends the safe action except a deadline miss.
# Both lie far above the guest stalls (40-50 ms in CI, over 100 ms on a loaded host), which would
# otherwise end a lock-step exchange in a timeout cycle that no fault caused; a stall past them
# (up to 1.5 s seen) gives a stale timeout cycle, a timing fault, which the per-fault checks
# (soak_fault_verdict.py) tell from the fault's own kind. The deadline, 100 ms from the trigger
# frame's arrival: each miss is accounted for exactly; the miss limit is out of reach, so that
# misses never turn the state.
PERIOD_US = 500000
STALE_MS = 400
DEADLINE_US = 100000
MISS_LIMIT = 100000
E2E_FAULT_LIMIT = 1  # one rejected sensor frame is a fault: E2E shows at the first faulty cycle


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


if __name__ == "__main__":
    sys.exit(main())

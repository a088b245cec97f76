"""The flood scenario of ecu_hil.py (hil.ecu_cangen_flood_on_other_ids_leaves_the_period_intact).

cangen at full rate on other ids, between a run without it before and one after: none of its
frames without it, and with it more of them than frames of every other id in the same 3 s (the
flood run repeated, at most 3 times, until it is so), the median wake latency and cycle time
within the baseline's p99, RUN throughout, no foreign frame in the ECU's socket, no page fault in
the loop after warm-up; the tails (p99, misses, skipped periods) and the frame rates are printed,
not judged. The flood's frames are counted by the kernel, for a socket subscribed to its id and
never read (FloodWitness).
"""
import os
import socket
import struct
import subprocess
import time

from ecu_peer import (EVENTUALLY_S, FUNCTIONAL_STALE_MS, Ecu, Peer, check, stop_while_driving,
                      transitions)


FLOOD_ID = 0x555
FLOOD_ATTEMPTS = 3


def can_filter_matches(iface, can_id):
    """How many frames the kernel's CAN core has matched against the receive filters for exactly
    this standard id on iface (/proc/net/can/rcvlist_sff and rcvlist_fil: 'matches'); None if the
    kernel does not list it. Counted at delivery, before any socket queue, so nothing need read
    the socket and nothing is lost to a full queue."""
    total = None
    for name in ("rcvlist_sff", "rcvlist_fil"):
        try:
            with open("/proc/net/can/" + name) as f:
                lines = f.read().splitlines()
        except OSError:
            continue
        for line in lines:
            fields = line.split()
            # device can_id can_mask function userdata matches ident
            if len(fields) == 7 and fields[0] == iface and fields[1] == "%03x" % can_id:
                total = (total or 0) + int(fields[5])
    return total


class FloodWitness:
    """A socket subscribed to the flood's id and never read: the kernel counts its matches."""

    def __init__(self, iface):
        self.iface = iface
        self.sock = socket.socket(socket.PF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
        self.sock.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER,
                             struct.pack("=II", FLOOD_ID, 0xC00007FF))
        self.sock.bind((iface,))

    def count(self):
        return can_filter_matches(self.iface, FLOOD_ID)

    def close(self):
        self.sock.close()


def flood_run(args, name, with_flood):
    """3 s of RUN, with or without cangen flooding other ids; the ECU's summary and the bus:
    frames/s of any id (the interface's counter) and of the flood's id (the witness), and the
    frames of the other ids. cangen starts before and stops after the ECU: starting and ending
    a process stalls the whole UML guest (its kernel is not preemptible), which says nothing
    about the flood."""
    flood = None
    if with_flood:
        flood = subprocess.Popen(["cangen", args.iface, "-g", "0", "-I", "%X" % FLOOD_ID, "-L",
                                  "8", "-D", "i", "-p", "1"], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL, preexec_fn=normal_scheduling)
        time.sleep(0.5)
    # The default deadline (half the period): misses are counted and printed, not left to turn
    # the state (a miss streak would only blur what the flood did to the inputs). The stale
    # limit is far above the guest's stalls: with the flood, a stall aged the inputs to 372 ms
    # and at 200 ms the loop went DEGRADED for it; staleness is the silence scenario's.
    ecu = Ecu(args, name, ["--period-us", "10000", "--stale-ms", str(FUNCTIONAL_STALE_MS),
                           "--miss-limit", "100000", "--rt-priority", "80", "--cpu", "0"])
    peer = Peer(args.iface)
    peer.wait_for_ecu()
    reached, *_ = peer.drive(EVENTUALLY_S, until="RUN")
    check(reached, "%s: RUN within %.0f s" % (name, EVENTUALLY_S))
    stats = "/sys/class/net/%s/statistics/rx_packets" % args.iface
    witness = FloodWitness(args.iface)
    flood_before = witness.count()
    with open(stats) as f:
        rx_before = int(f.read())
    start = time.monotonic()
    peer.drive(3.0)
    seconds = time.monotonic() - start
    with open(stats) as f:
        frames = int(f.read()) - rx_before
    flood_after = witness.count()
    witness.close()
    code, summary = stop_while_driving(ecu, peer)
    if flood:
        flood.terminate()
        flood.wait()
    check(code == 0 and summary is not None, "%s: flipnet-ecu exit status %s" % (name, code))
    flood_frames = None if None in (flood_before, flood_after) else flood_after - flood_before
    return {"name": name, "summary": summary, "seconds": seconds, "frames": frames,
            "flood_frames": flood_frames}


def normal_scheduling():
    """cangen must not inherit the peer's SCHED_FIFO: at -g 0 it would never yield."""
    os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))


def flooded(run):
    """The stimulus happened: the flood's frames outnumbered those of every other id (the
    peer's sensors, the ECU's actions and status) on the bus in the same 3 s. A guest the host
    starves sends fewer frames of both, so the comparison holds where a fixed rate would not
    (515 frames/s in all on a quiet host, against 16,800 in CI); without the flood the witness
    counts none."""
    n = run["flood_frames"]
    return n is not None and n > run["frames"] - n


def flood_checks(before, loud, after):
    """The flood scenario's checks as (condition, text). Timing is judged only against the runs
    without the flood just before and after it in the same boot, and only where a shared host
    can keep it: the median. The tails (p99, max, deadline misses, skipped periods) are guest
    stalls on that host, with or without a flood, and are printed, not judged."""
    checks = []
    for run in (before, after):
        checks.append((run["flood_frames"] == 0, "%s: no frame on 0x%X without the flood (%s)"
                       % (run["name"], FLOOD_ID, run["flood_frames"])))
    n = loud["flood_frames"]
    checks.append((flooded(loud), "%s: %s frames on 0x%X outnumber the %s of the other ids in "
                   "the same %.1f s" % (loud["name"], n, FLOOD_ID,
                                        None if n is None else loud["frames"] - n,
                                        loud["seconds"])))
    b, l, a = before["summary"], loud["summary"], after["summary"]
    # The period is intact when the flood leaves the typical cycle inside the baseline's own
    # spread: its median wake-up, and its median cycle (the drain is where foreign frames would
    # cost), no later than the baseline's 99th percentile, the larger of the runs around it.
    for key, what in (("wake_latency", "wake latency"), ("cycle", "cycle time")):
        bound = max(b[key]["p99_us"], a[key]["p99_us"])
        checks.append((l[key]["p50_us"] <= bound,
                       "median %s with the flood %.0f us <= the baseline's p99 %.0f us (before "
                       "%.0f, after %.0f; median %.0f and %.0f)"
                       % (what, l[key]["p50_us"], bound, b[key]["p99_us"], a[key]["p99_us"],
                          b[key]["p50_us"], a[key]["p50_us"])))
    return checks


def flood_logic_checks(run):
    """What must hold in every run with the flood, however much it flooded."""
    s = run["summary"]
    rt = s["realtime"]
    return [
        (s["frames"]["not_bound"] == 0 and s["frames"]["kernel_rx_drops"] == 0,
         "%s: the filters kept the flood out of the ECU's socket: no foreign frame, no drop"
         % run["name"]),
        (transitions(s) == [("INIT", "WARMUP"), ("WARMUP", "RUN")],
         "%s: RUN throughout the flood: %s" % (run["name"], transitions(s))),
        (rt["memory_locked"] and rt["fifo"] and rt["page_faults_after_warmup"] == 0,
         "%s: memory locked, SCHED_FIFO, %s page faults in the loop after warm-up"
         % (run["name"], rt["page_faults_after_warmup"])),
    ]


def print_flood_run(run):
    s = run["summary"]
    w, c = s["wake_latency"], s["cycle"]
    print("%s: %d cycles in %.2f s, %.0f frames/s on the bus (0x%X: %s/s), deadline misses %d, "
          "skipped periods %d, wake p50 %.0f p99 %.0f max %.0f us, cycle p50 %.0f p99 %.0f us, "
          "input age max %.0f us"
          % (run["name"], s["cycles"], s["duration_s"], run["frames"] / run["seconds"], FLOOD_ID,
             "-" if run["flood_frames"] is None else "%.0f" % (run["flood_frames"] / run["seconds"]),
             s["deadline_misses"], s["skipped_periods"], w["p50_us"], w["p99_us"], w["max_us"],
             c["p50_us"], c["p99_us"], s["input_age"]["max_us"]), flush=True)


def scenario_flood(args):
    # The peer is the vehicle's sensor ECU: real time like flipnet-ecu, above the flood.
    os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(70))
    # The baseline before and after the flood, so that a change of the host's load during the
    # scenario shows in the baseline too. The flood run is repeated (at most FLOOD_ATTEMPTS
    # times) until it flooded: a host that starves the guest can hold cangen to a few hundred
    # frames/s, and a flood that did not happen proves nothing about the period.
    before = flood_run(args, "flood_baseline_before", False)
    if before["summary"] is None:
        return
    print_flood_run(before)
    loud = None
    for attempt in range(1, FLOOD_ATTEMPTS + 1):
        loud = flood_run(args, "flood" if attempt == 1 else "flood_%d" % attempt, True)
        if loud["summary"] is None:
            return
        print_flood_run(loud)
        for ok, text in flood_logic_checks(loud):
            check(ok, text)
        if flooded(loud):
            break
        print("%s: the flood did not outnumber the other frames; again (%d of at most %d)"
              % (loud["name"], attempt, FLOOD_ATTEMPTS), flush=True)
    after = flood_run(args, "flood_baseline_after", False)
    if after["summary"] is None:
        return
    print_flood_run(after)
    for ok, text in flood_checks(before, loud, after):
        check(ok, text)

#!/usr/bin/python3
"""HIL scenarios of flipnet-ecu on a real kernel CAN stack (run inside scripts/can-bench.sh).

  ecu_hil.py SCENARIO --ecu FLIPNET_ECU --model LANE_KEEPING_BLOB --work DIR [--replay REPLAY]
             [--observations CSV] [--iface vcan0]

The peer is python-can and knows models/lane-keeping/lane-keeping.dbc on its own terms (the
layout below, E2E Profile 05 from e2e_frames.py); the ECU is the real binary, started here as a
subprocess. Scenarios (each one CTest entry, docs/ecu.md "HIL tests"):
  open_loop  the recorded stream frame by frame (lock-step, --trigger): decoded actions equal
             flipnet-replay's on the same quantized stream, step for step; WARMUP sends the safe
             action until the window is full; every action frame passes the peer's E2E check
  silence    sensors stop: the safe action within stale-ms plus one period (plus the run's own
             longest wake-up and cycle), RUN again after; repeated (at most 5 times) while a
             guest stall had the ECU out of RUN when the sensors went silent
  e2e        corrupted and repeated frames are ignored and counted, RUN throughout; a streak of
             --e2e-fault-limit rejections is a fault (DEGRADED), then RUN again
  e2e_triggered  the same with --trigger: a rejected trigger frame starts no cycle
  flood      cangen at full rate on other ids, between a run without it before and one after:
             none of its frames without it, and with it more of them than frames of every other
             id in the same 3 s (the flood run repeated, at most 3 times, until it is so), the
             median wake latency and cycle time within the baseline's p99, RUN throughout, no
             foreign frame in the ECU's socket, no page fault in the loop after warm-up; the
             tails (p99, misses, skipped periods) and the frame rates are printed, not judged
  link       the interface down and up: DEGRADED for link down while down, RUN again after
  sigterm    SIGTERM: the ECU's last frame on the bus is the (fixed) safe action
Where timing is not the subject, stale limits, deadlines, trigger timeouts and miss limits lie
far above the whole-guest stalls of a shared host (up to 1.5 s seen), and waits for an eventual
condition (the first status frame, RUN again) last EVENTUALLY_S, ending as soon as it holds.
Exit 0 when every check of the scenario holds; each failed check is printed.
"""
import argparse
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import time

import can

from e2e_frames import e2e_p05_crc_ok, e2e_p05_protect, get_intel, put_intel, raw_of, self_check

SENSORS_ID, SENSORS_DATA_ID = 0x100, 0x1100  # LK_Sensors
SENSORS_MAX_DELTA = 2  # models/manifest.json: --e2e LK_Sensors:0x1100:2
STEER_ID, STEER_DATA_ID = 0x200, 0x1200  # LK_SteerCmd
STATUS_ID = 0x700  # FLIPNET_Status
LATERAL = (24, 16, 0.0005)  # LateralError 24|16@1- (0.0005,0) m
HEADING = (40, 16, 0.001)  # HeadingError 40|16@1- (0.001,0) deg
STEER = (24, 16, 0.0001)  # SteerRequest 24|16@1- (0.0001,0)
STATES = {0: "INIT", 1: "WARMUP", 2: "RUN", 3: "DEGRADED"}
PERIOD_S = 0.010
# The guest stalls as a whole, from tens of ms up to about 1.5 s, on a shared host (the
# hypervisor's steal on UML's ptrace-heavy scheduling; neighbours' load). Where timing is not the
# subject the limits lie far above that: an input must be older than 10 s to be stale.
FUNCTIONAL_STALE_MS = 10000
# The silence scenario's limit: staleness is its subject, judged against the same run's stalls;
# at 50 ms, stalls of 46 ms (seen on a quiet host) had the ECU out of RUN before the silence.
SILENCE_STALE_MS = 200
# How long an eventual condition (the first status frame, RUN, RUN again, DEGRADED after the
# stimulus) may take: ended as soon as it holds, so only a failure waits it out.
EVENTUALLY_S = 30.0
# What the guest's timing alone makes the ECU report (docs/ecu.md, "States"): a late cycle, an
# input aged by a stall, a trigger that came after the timeout.
TIMING_FAULTS = {"stale input", "deadline missed", "deadline misses in a row",
                 "no trigger frame in the period"}

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what, flush=True)
    if not condition:
        failures.append(what)


def quantized(value, factor):
    return raw_of(value, factor, 0, 16, True) * factor


def sensor_payload(lateral, heading, counter):
    payload = bytearray(8)
    put_intel(payload, LATERAL[0], LATERAL[1], raw_of(lateral, LATERAL[2], 0, 16, True))
    put_intel(payload, HEADING[0], HEADING[1], raw_of(heading, HEADING[2], 0, 16, True))
    e2e_p05_protect(payload, counter, SENSORS_DATA_ID)
    return payload


class Ecu:
    """flipnet-ecu as a subprocess, its stderr in WORK/NAME.log and summary in WORK/NAME.json."""

    def __init__(self, args, name, extra):
        self.log_path = os.path.join(args.work, name + ".log")
        self.json_path = os.path.join(args.work, name + ".json")
        command = [args.ecu, "--model", args.model, "--can", args.iface, "--status-id", "0x700",
                   "--stats-json", self.json_path, "--force"] + extra
        print("+ " + " ".join(command), flush=True)
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen(command, stdout=self.log, stderr=subprocess.STDOUT)

    def stop(self, sig=signal.SIGTERM):
        if self.process.poll() is None:
            self.process.send_signal(sig)
        try:
            code = self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            code = self.process.wait()
        self.log.close()
        with open(self.log_path) as f:
            print(f.read(), end="", flush=True)
        summary = None
        if os.path.exists(self.json_path):
            with open(self.json_path) as f:
                summary = json.load(f)
        return code, summary


class Peer:
    """The vehicle side: sends LK_Sensors, reads LK_SteerCmd and FLIPNET_Status."""

    def __init__(self, iface):
        self.bus = can.Bus(interface="socketcan", channel=iface,
                           can_filters=[{"can_id": STEER_ID, "can_mask": 0x7FF},
                                        {"can_id": STATUS_ID, "can_mask": 0x7FF}])
        self.counter = 0
        self.sent_log = []  # (E2E counter, CRC intact) of every sensor frame sent
        self.send_failures = 0
        self.state = None  # the last status frame's FLIPNET_State
        self.status = None
        self.steer = None
        self.steer_frames = []  # (timestamp, steer, counter, crc_ok)
        self.status_frames = []  # (timestamp, state name, payload)
        self.last_frame = None  # the last frame of the ECU: (id, timestamp, payload)

    def send(self, lateral, heading, corrupt=False, repeat=False):
        counter = (self.counter - 1) % 256 if repeat else self.counter
        payload = sensor_payload(lateral, heading, counter)
        if corrupt:
            payload[4] ^= 0x10  # one bit of LateralError after the CRC was computed
        if not repeat:
            self.counter = (self.counter + 1) % 256
        try:
            self.bus.send(can.Message(arbitration_id=SENSORS_ID, is_extended_id=False,
                                      data=payload))
            self.sent_log.append((counter, not corrupt))
            return True
        except can.CanError:
            self.send_failures += 1
            return False  # ENETDOWN while the link test has the interface down

    def poll(self, timeout):
        """Reads one ECU frame (or none within timeout); returns 'steer', 'status' or None."""
        try:
            msg = self.bus.recv(timeout=timeout)
        except can.CanError:  # ENETDOWN, once, while the link test has the interface down
            time.sleep(min(timeout, PERIOD_S))
            return None
        if msg is None or msg.is_error_frame:
            return None
        data = bytes(msg.data)
        self.last_frame = (msg.arbitration_id, msg.timestamp, data)
        if msg.arbitration_id == STEER_ID:
            self.steer = get_intel(data, STEER[0], STEER[1], True) * STEER[2]
            self.steer_frames.append((msg.timestamp, self.steer, data[2],
                                      e2e_p05_crc_ok(data, STEER_DATA_ID)))
            return "steer"
        if msg.arbitration_id == STATUS_ID:
            self.state = STATES.get(data[0] & 0x0F, "?")
            self.status = data
            self.status_frames.append((msg.timestamp, self.state, data))
            return "status"
        return None

    def listen(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.poll(max(0.0, end - time.monotonic()))

    def wait_for_ecu(self, timeout=EVENTUALLY_S):
        """Until the first status frame: the ECU's socket is open, so it sees every frame sent
        from now on (a receiver that joins mid-stream rightly rejects its first E2E frame)."""
        end = time.monotonic() + timeout
        while self.state is None and time.monotonic() < end:
            self.poll(0.1)
        check(self.state is not None, "the ECU's status frames are on the bus")

    def drain(self):
        """Reads what is queued on our socket until nothing more comes (the ECU has exited)."""
        while self.poll(0.2) is not None:
            pass

    def exchange(self, lateral, heading, timeout=EVENTUALLY_S, **kwargs):
        """Sends one observation, returns (steer, state) of the cycle that answers it."""
        self.send(lateral, heading, **kwargs)
        steer = None
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            kind = self.poll(end - time.monotonic())
            if kind == "steer":
                steer = self.steer
            elif kind == "status" and steer is not None:
                return steer, self.state
        return None, None

    def drive(self, seconds, lateral=0.2, heading=1.0, until=None, corrupt_every=0,
              repeat_every=0):
        """Sends sensors every PERIOD_S for `seconds` (or until the state is `until`)."""
        end = time.monotonic() + seconds
        next_send = time.monotonic()
        sent = corrupted = repeated = 0
        while time.monotonic() < end:
            if until is not None and self.state == until:
                return True, sent, corrupted, repeated
            now = time.monotonic()
            if now >= next_send:
                n = sent + 1
                is_corrupt = corrupt_every and n % corrupt_every == 0
                is_repeat = repeat_every and n % repeat_every == 0 and not is_corrupt
                self.send(lateral, heading, corrupt=bool(is_corrupt), repeat=bool(is_repeat))
                sent += 1
                corrupted += 1 if is_corrupt else 0
                repeated += 1 if is_repeat else 0
                next_send += PERIOD_S
                if next_send < now:
                    next_send = now + PERIOD_S
            self.poll(max(0.0, min(next_send, end) - time.monotonic()))
        return until is None, sent, corrupted, repeated


def p05_rejections(sent_log, max_delta):
    """AUTOSAR E2E_P05Check over the frames as sent, on its own terms: a bad CRC is ERROR; after
    a good CRC the counter delta gives REPEATED (0), OK (1), OKSOMELOST (2..max_delta) or
    WRONGSEQUENCE, and the counter is taken whatever the delta. Only OK/OKSOMELOST pass."""
    last, rejected = 0xFF, 0
    for counter, crc_ok in sent_log:
        if not crc_ok:
            rejected += 1
            continue
        delta = (counter - last) % 256
        if delta == 0 or delta > max_delta:
            rejected += 1
        last = counter
    return rejected


def transitions(summary):
    return [(t["from"], t["to"]) for t in summary["transitions"]] if summary else []


def periodic(extra=(), stale_ms=FUNCTIONAL_STALE_MS):
    """A 10 ms loop whose deadline is the whole period and whose miss limit is out of reach: the
    functional scenarios must not turn on how a loaded host schedules UML (flood checks timing)."""
    return ["--period-us", "10000", "--deadline-us", "10000", "--miss-limit", "100000",
            "--stale-ms", str(stale_ms), "--rt-priority", "80"] + list(extra)


def degraded_faults(summary):
    """The faults of every transition into DEGRADED, one list per transition."""
    return [t["faults"] for t in summary["transitions"] if t["to"] == "DEGRADED"] if summary else []


def stop_while_driving(ecu, peer, sig=signal.SIGTERM):
    """A stop signal while the sensors keep coming, so the end of the test is no silence."""
    ecu.process.send_signal(sig)
    end = time.monotonic() + 5
    while ecu.process.poll() is None and time.monotonic() < end:
        peer.drive(0.05)
    code, summary = ecu.stop()
    peer.drain()  # the frames sent at shutdown, still queued on the peer's socket
    return code, summary


def scenario_open_loop(args):
    rows = []
    with open(args.observations) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                rows.append([float(v) for v in line.split(",")])
    quantized_path = os.path.join(args.work, "open_loop_observations.csv")
    with open(quantized_path, "w") as f:
        for lateral, heading in rows:
            f.write("%.9g,%.9g\n" % (quantized(lateral, LATERAL[2]), quantized(heading, HEADING[2])))
    replay_path = os.path.join(args.work, "open_loop_replay.csv")
    subprocess.run([args.replay, args.model, "-i", quantized_path, "-o", replay_path, "--force",
                    "--quiet"], check=True)
    with open(replay_path) as f:
        expected = [float(line.split(",")[0]) for line in f if line.strip() and line[0] != "#"]
    check(len(expected) == len(rows), "flipnet-replay gave %d actions for %d rows"
          % (len(expected), len(rows)))

    # The subject is the numbers, not the timing: the trigger timeout and the deadline are 5 s,
    # the stale limit 10 s and the miss limit out of reach, so no guest stall (46 ms on a quiet
    # host missed the default 25 ms deadline; up to 1.5 s seen) turns a step into a safe action,
    # a timeout cycle or a stale input (the blob's own limit is 150 ms).
    ecu = Ecu(args, "open_loop", ["--trigger", "LK_Sensors", "--period-us", "5000000",
                                  "--deadline-us", "5000000", "--miss-limit", "100000",
                                  "--stale-ms", str(FUNCTIONAL_STALE_MS)])
    peer = Peer(args.iface)
    # The first timeout cycle's status frame says the ECU is up and listening.
    peer.listen(0.0)
    start = time.monotonic()
    while peer.state is None and time.monotonic() - start < EVENTUALLY_S:
        peer.poll(0.5)
    check(peer.state == "INIT", "the ECU reports INIT before the first sensor frame")
    got = []
    for lateral, heading in rows:
        steer, state = peer.exchange(lateral, heading)
        got.append((steer, state))
        if steer is None and ecu.process.poll() is not None:
            break  # the ECU is gone: every step from here on differs
    got += [(None, None)] * (len(rows) - len(got))
    code, summary = ecu.stop()
    check(code == 0, "flipnet-ecu exit status %s" % code)
    obs_len = 16
    warmup_ok = all(s == "WARMUP" and a == 0.0 for a, s in got[:obs_len - 1])
    check(warmup_ok, "steps 0-%d: WARMUP and the safe action 0" % (obs_len - 2))
    worst, mismatches = 0.0, 0
    for k in range(obs_len - 1, len(rows)):
        steer, state = got[k]
        if steer is None or state != "RUN":
            mismatches += 1
            continue
        # replay prints the float action exactly (9 digits); both sides scale it in double and
        # round half away from zero, so the raw values must be equal, not just close.
        want = quantized(max(-1.0, min(1.0, expected[k])), STEER[2])
        worst = max(worst, abs(steer - want))
        if abs(steer - want) > 1e-9:
            mismatches += 1
    check(mismatches == 0, "steps %d-%d: RUN with flipnet-replay's action quantized to 1e-4, "
          "raw value for raw value (%d of %d differ, worst %.2g)"
          % (obs_len - 1, len(rows) - 1, mismatches, len(rows) - obs_len + 1, worst))
    frames = peer.steer_frames
    check(all(crc for _, _, _, crc in frames), "all %d action frames pass the peer's E2E CRC check"
          % len(frames))
    counters = [c for _, _, c, _ in frames]
    check(all((b - a) % 256 == 1 for a, b in zip(counters, counters[1:])),
          "the action frames' E2E counter steps by 1")
    if summary:
        check(summary["frames"]["e2e_rejected"] == 0 and summary["deadline_misses"] == 0,
              "no E2E rejection, no deadline miss (5 s deadline)")
        check(summary["cycles_in_state"]["RUN"] == len(rows) - obs_len + 1,
              "RUN cycles %d" % summary["cycles_in_state"]["RUN"])


def last_frame_stamp(bus):
    """The kernel stamp of the last frame queued on `bus` (None if none)."""
    stamp = None
    while True:
        msg = bus.recv(timeout=0.0)
        if msg is None:
            return stamp
        stamp = msg.timestamp


SILENCE_ATTEMPTS = 5


def silence_attempt(args, peer):
    """RUN, 0.5 s of sensor frames, then none until a DEGRADED status frame (or EVENTUALLY_S).
    Returns the kernel stamp of our last sensor frame and the policy's last action before."""
    # Our own sensor frames, looped back with the kernel's stamp: the same clock as the ECU's
    # frames, so the delay judged has no Python scheduling in it. Opened now, so that its queue
    # holds the last 0.5 s only.
    echo = can.Bus(interface="socketcan", channel=args.iface,
                   can_filters=[{"can_id": SENSORS_ID, "can_mask": 0x7FF}])
    peer.drive(0.5)
    policy_steer = peer.steer
    seen = len(peer.status_frames)
    end = time.monotonic() + EVENTUALLY_S
    while time.monotonic() < end and all(state != "DEGRADED"
                                         for _, state, _ in peer.status_frames[seen:]):
        peer.poll(0.1)
    last_sent = last_frame_stamp(echo)
    echo.shutdown()
    return last_sent, policy_steer


def scenario_silence(args):
    ecu = Ecu(args, "silence", periodic(stale_ms=SILENCE_STALE_MS))
    peer = Peer(args.iface)
    peer.wait_for_ecu()
    stale_s = SILENCE_STALE_MS / 1000
    # The delay is judged only from a silence that began in RUN: a guest stall longer than the
    # stale limit just before it would have the ECU DEGRADED already (for that stale input),
    # and says nothing about the silence. Then the silence is repeated, at most
    # SILENCE_ATTEMPTS times; a loop that is never in RUN after the last frame fails below.
    for attempt in range(1, SILENCE_ATTEMPTS + 1):
        reached, *_ = peer.drive(EVENTUALLY_S, until="RUN")
        if not reached:
            break
        last_sent, policy_steer = silence_attempt(args, peer)
        after = [f for f in peer.status_frames if last_sent is not None and f[0] > last_sent]
        if not after or after[0][1] == "RUN":
            break
        print("silence %d: the first cycle after the last sensor frame was %s, not RUN (a guest "
              "stall before the silence); again" % (attempt, after[0][1]), flush=True)
    check(reached, "RUN within %.0f s of sensor frames" % EVENTUALLY_S)
    if not reached:
        ecu.stop()
        return
    check(last_sent is not None, "our own sensor frames came back with their kernel stamps")
    check(policy_steer not in (None, 0.0), "the policy's action before was not the safe one (%s)"
          % policy_steer)
    check(bool(after) and after[0][1] == "RUN", "RUN in the first cycle after the last sensor "
          "frame (silence %d of at most %d)" % (attempt, SILENCE_ATTEMPTS))
    degraded = next((f for f in after if f[1] == "DEGRADED"), None)
    check(degraded is not None, "DEGRADED after the sensors went silent")
    safe_at = None
    if degraded is not None:
        # The cycle's action frame goes out just before its status frame.
        action = [f for f in peer.steer_frames if f[0] <= degraded[0]][-1]
        safe_at = action[0]
        check(action[1] == 0.0, "the DEGRADED cycle sends the safe action 0 (got %s)" % action[1])
    resumed_at = time.monotonic()
    back, *_ = peer.drive(EVENTUALLY_S, until="RUN")
    check(back, "RUN again %.2f s after the sensors resumed" % (time.monotonic() - resumed_at))
    code, summary = ecu.stop()
    check(code == 0, "flipnet-ecu exit status %s" % code)
    if safe_at is not None and last_sent is not None and summary:
        # The first cycle whose grid point lies past stale-ms sees the input stale: it sends the
        # safe action at most a period, its wake-up and its cycle later. The wake-up and cycle
        # allowed are the longest this run had (a guest stall shows there); the 2 ms either side
        # are the ECU's conversion of the frame's stamp to CLOCK_MONOTONIC, read in the guest.
        delay = safe_at - last_sent
        wake_s = summary["wake_latency"]["max_us"] * 1e-6
        cycle_s = summary["cycle"]["max_us"] * 1e-6
        bound = stale_s + PERIOD_S + wake_s + cycle_s + 0.002
        check(delay >= stale_s - 0.002, "not before stale-ms (%.1f ms after the last sensor "
              "frame, kernel stamps both)" % (delay * 1e3))
        check(delay <= bound, "safe action %.1f ms after the last sensor frame <= stale-ms %d + "
              "period %.0f + this run's longest wake-up %.1f and cycle %.1f + 2 ms = %.1f ms"
              % (delay * 1e3, SILENCE_STALE_MS, PERIOD_S * 1e3, wake_s * 1e3, cycle_s * 1e3,
                 bound * 1e3))
    if summary and degraded is not None:
        # The silence's transition is the one of the DEGRADED status frame's cycle (its alive
        # counter is the cycle number, modulo 256).
        alive = degraded[2][1]
        moves = summary["transitions"]
        mine = [t for t in moves if t["to"] == "DEGRADED" and t["cycle"] % 256 == alive]
        check(len(mine) == 1 and mine[0]["from"] == "RUN" and "stale input" in mine[0]["faults"],
              "the silence's transition (cycle %s): RUN -> DEGRADED for stale input: %s"
              % ([t["cycle"] for t in mine], [(t["from"], t["faults"]) for t in mine]))
        check(bool(mine) and any(t["from"] == "DEGRADED" and t["to"] == "RUN" and
                                 t["cycle"] > mine[0]["cycle"] for t in moves),
              "RUN again after it: %s" % transitions(summary))
        faults = degraded_faults(summary)
        check(all(set(f) <= TIMING_FAULTS for f in faults),
              "every DEGRADED for a timing fault (the silence, or a guest stall past stale-ms): "
              "%s" % faults)


def scenario_e2e(args, triggered=False):
    name = "e2e_triggered" if triggered else "e2e"
    # Triggered: a rejected trigger frame starts no cycle; the timeout (10 sensor periods) is
    # what a lost trigger costs, one safe action, never the state. A timeout cycle is not
    # fault-free: at 30 ms, the peer's own gaps under load kept the ECU from recovering for 3 s.
    # Both: the 10 s stale limit and the unreachable miss limit leave the E2E check the only
    # fault a guest stall cannot cause (at 200 ms, stalls of up to 1.5 s could).
    timing = ["--trigger", "LK_Sensors", "--period-us", "100000", "--deadline-us", "10000",
              "--miss-limit", "100000", "--stale-ms", str(FUNCTIONAL_STALE_MS),
              "--rt-priority", "80"] if triggered else periodic()
    ecu = Ecu(args, name, timing)
    peer = Peer(args.iface)
    peer.wait_for_ecu()
    reached, *_ = peer.drive(EVENTUALLY_S, until="RUN")
    check(reached, "RUN within %.0f s" % EVENTUALLY_S)
    _, sent, corrupted, repeated = peer.drive(3.0, corrupt_every=10, repeat_every=25)
    peer.drive(0.1)
    moves_before_streak = len(peer.status_frames)
    # Then a streak: --e2e-fault-limit (3) rejected frames in a row are a fault.
    for _ in range(4):
        peer.send(0.2, 1.0, corrupt=True)
        peer.listen(PERIOD_S)
    # Triggered, the fault shows at the next timeout cycle, up to one timeout later.
    end = time.monotonic() + EVENTUALLY_S
    while peer.state != "DEGRADED" and time.monotonic() < end:
        peer.poll(0.05)
    streak_degraded = any(state == "DEGRADED" for _, state, _ in peer.status_frames[moves_before_streak:])
    check(streak_degraded, "4 corrupted frames in a row: DEGRADED")
    resumed_at = time.monotonic()
    back, *_ = peer.drive(EVENTUALLY_S, until="RUN")
    check(back, "RUN again %.2f s after good frames" % (time.monotonic() - resumed_at))
    peer.drive(0.1)
    code, summary = stop_while_driving(ecu, peer)
    check(peer.send_failures == 0, "every sensor frame was sent (%d failures)" % peer.send_failures)
    check(code == 0, "flipnet-ecu exit status %s" % code)
    rejected = summary["frames"]["e2e_rejected"] if summary else -1
    drops = summary["frames"]["kernel_rx_drops"] if summary else -1
    expected = p05_rejections(peer.sent_log, SENSORS_MAX_DELTA)
    # The count is exact only for the frames the ECU's socket got: a kernel drop is counted.
    check(drops == 0, "no kernel drop on the ECU's socket (%d)" % drops)
    check(rejected == expected, "E2E rejections %d, the peer's own E2E check expects %d (%d "
          "corrupted and %d repeated among %d frames)" % (rejected, expected, corrupted, repeated,
                                                        len(peer.sent_log)))
    check(peer.status is not None and peer.status[6] == min(255, rejected),
          "the status frame's FLIPNET_E2eRejections says %s" % (peer.status[6] if peer.status else None))
    moves = transitions(summary)
    check(moves[:2] == [("INIT", "WARMUP"), ("WARMUP", "RUN")] and
          moves[2:] == [("RUN", "DEGRADED"), ("DEGRADED", "RUN")],
          "RUN throughout the single rejections, DEGRADED only for the streak: %s" % moves)
    if summary:
        faults = [t["faults"] for t in summary["transitions"] if t["to"] == "DEGRADED"]
        check(faults and "E2E failure" in faults[0], "the streak's fault: %s" % faults)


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


def scenario_link(args):
    # The 10 s stale limit: the link, down for under a second, is the one fault this run can
    # have (at 50 ms, a guest stall had the loop DEGRADED for stale input before the link went
    # down, and held recovery off for over 3 s with inputs aged up to 1.49 s).
    ecu = Ecu(args, "link", periodic())
    peer = Peer(args.iface)
    peer.wait_for_ecu()
    reached, *_ = peer.drive(EVENTUALLY_S, until="RUN")
    check(reached, "RUN within %.0f s" % EVENTUALLY_S)
    # `ip` runs beside the peer, which keeps sending: starting a process stalls a UML guest for
    # tens of ms, and a peer waiting for it would make the inputs stale before the link is down.
    down = subprocess.Popen(["ip", "link", "set", args.iface, "down"])
    peer.drive(0.4)
    check(down.wait() == 0, "ip link set down")
    # Down for 0.2 s more after `ip` returned, however late the guest ran it: the ECU, above
    # the peer, has run its cycles in that time (one every 10 ms).
    peer.drive(0.2)
    up = subprocess.Popen(["ip", "link", "set", args.iface, "up"])
    peer.drive(0.2)
    check(up.wait() == 0, "ip link set up")
    peer.state = None
    resumed_at = time.monotonic()
    back, *_ = peer.drive(EVENTUALLY_S, until="RUN")
    check(back, "RUN again %.2f s after the interface came back up"
          % (time.monotonic() - resumed_at))
    peer.drive(0.2)
    code, summary = stop_while_driving(ecu, peer, signal.SIGINT)
    check(code == 0, "flipnet-ecu exit status %s after SIGINT (it survived the link going down)" % code)
    moves = transitions(summary)
    check(moves == [("INIT", "WARMUP"), ("WARMUP", "RUN"), ("RUN", "DEGRADED"), ("DEGRADED", "RUN")],
          "state history %s" % moves)
    if summary:
        faults = degraded_faults(summary)
        check(bool(faults) and "link down" in faults[0] and
              set(faults[0]) <= TIMING_FAULTS | {"link down"},
              "DEGRADED for the link, not only for the silence it causes (and only timing "
              "faults beside it): %s" % faults)
        frames = summary["frames"]
        check(frames["link_down_events"] >= 1 and frames["link_up_events"] >= 1,
              "link down/up events %d/%d" % (frames["link_down_events"], frames["link_up_events"]))


def scenario_sigterm(args):
    # --cpu 7 does not exist in the one-CPU guest: a warning, not a failure.
    ecu = Ecu(args, "sigterm", periodic(["--safe-action", "0.125", "--cpu", "7"]))
    peer = Peer(args.iface)
    peer.wait_for_ecu()
    reached, *_ = peer.drive(EVENTUALLY_S, until="RUN")
    check(reached, "RUN within %.0f s" % EVENTUALLY_S)
    peer.drive(0.3)
    ecu.process.send_signal(signal.SIGTERM)
    peer.listen(1.0)
    code, summary = ecu.stop()
    peer.drain()  # whatever a guest stall held back: the ECU has exited, its frames are queued
    check(code == 0, "flipnet-ecu exit status %s after SIGTERM" % code)
    last = peer.last_frame
    check(last is not None and last[0] == STEER_ID, "the last ECU frame on the bus is the action "
          "frame (id %s)" % (hex(last[0]) if last else None))
    if last is not None and last[0] == STEER_ID:
        steer = get_intel(last[2], STEER[0], STEER[1], True) * STEER[2]
        check(abs(steer - 0.125) < 1e-9 and e2e_p05_crc_ok(last[2], STEER_DATA_ID),
              "it carries the safe action 0.125 (got %s) with a valid E2E CRC" % steer)
    check(summary is not None and summary["stopped_by"] == "signal", "the summary says stopped by "
          "a signal")
    with open(ecu.log_path) as f:
        log = f.read()
    check("flipnet-ecu: warning: CPU affinity" in log and summary is not None and
          not summary["realtime"]["pinned"] and summary["realtime"]["warnings"],
          "an affinity the system refuses is a warning in the log and the summary, and the loop ran")


SCENARIOS = {
    "open_loop": scenario_open_loop,
    "silence": scenario_silence,
    "e2e": scenario_e2e,
    "e2e_triggered": lambda args: scenario_e2e(args, triggered=True),
    "flood": scenario_flood,
    "link": scenario_link,
    "sigterm": scenario_sigterm,
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenario", choices=sorted(SCENARIOS))
    parser.add_argument("--ecu", required=True)
    parser.add_argument("--model", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--replay")
    parser.add_argument("--observations")
    parser.add_argument("--iface", default=os.environ.get("CAN_BENCH_FD_IF", "vcan0"))
    args = parser.parse_args()
    self_check()
    os.makedirs(args.work, exist_ok=True)
    SCENARIOS[args.scenario](args)
    print("%s: %s" % (args.scenario, "PASS" if not failures else "FAIL (%d)" % len(failures)),
          flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

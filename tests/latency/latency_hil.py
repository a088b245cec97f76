#!/usr/bin/python3
"""flipnet-latency --can against a real flipnet-ecu --trigger on the vcan bench (run inside
scripts/can-bench.sh; docs/latency.md).

  latency_hil.py --latency FLIPNET_LATENCY --ecu FLIPNET_ECU --model LANE_KEEPING_BLOB --work DIR
                 [--iface vcan0] [--steps 300] [--order ecu-first|probe-first]

The ECU runs the shipped lane-keeping FlipNet, triggered by LK_Sensors; the probe sends those
frames from the blob's own binding on a 10 ms grid and waits for LK_SteerCmd. Checks: every
exchange is either answered or counted lost, the statistics are ordered and positive, the
interval comes from kernel stamps, no page fault or heap call in the measured exchanges, the CSV
and SVG outputs, and the ECU's own summary agrees (it ran a triggered cycle for every answer,
every triggered cycle answered a frame of ours, in RUN for the measured ones, and its compute
time is part of what the probe measured).
--order probe-first starts the ECU only once the probe's first trigger frame is on the bus, with
a peer timeout (5 s) far past the ECU's trigger timeout (300 ms): the ECU never sees that frame,
and its first timeout cycle's frame falls inside the probe's first exchange, which must not count
it as an answer.
Exit 0 when every check holds; each failed check is printed.
"""
import argparse
import json
import os
import signal
import socket
import struct
import subprocess
import sys
import xml.dom.minidom

failures = []
SENSORS_ID = 0x100  # LK_Sensors, the trigger


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what, flush=True)
    if not condition:
        failures.append(what)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--latency", required=True)
    parser.add_argument("--ecu", required=True)
    parser.add_argument("--model", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--iface", default=os.environ.get("CAN_BENCH_FD_IF", "vcan0"))
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--order", default="ecu-first", choices=("ecu-first", "probe-first"))
    args = parser.parse_args()
    probe_first = args.order == "probe-first"
    os.makedirs(args.work, exist_ok=True)
    paths = {kind: os.path.join(args.work, "latency." + kind) for kind in ("json", "csv", "svg")}
    ecu_json = os.path.join(args.work, "ecu.json")

    # ecu-first: the probe's connect phase waits for the ECU's first frame (starting a process
    # stalls the UML guest for tens of ms, so either may open its socket first). The trigger
    # timeout (300 ms) is far beyond the probe's 10 ms grid, so no timeout cycle sends an
    # actuator frame nobody asked for once the exchanges run, unless the whole guest stalls
    # (tens of ms up to 1.5 s on a shared host): then the ECU, above the probe, runs its timeout
    # cycle before the probe's next exchange, which counts the frame as unexpected. The stale
    # limit (10 s) and the miss limit lie far above such stalls, so that none turns the state:
    # at the blob's 150 ms, a stall between a trigger frame's arrival and its cycle would have
    # the ECU DEGRADED for 16 cycles. The probe waits 5 s for each answer and 30 s to connect.
    ecu_command = [args.ecu, "--model", args.model, "--can", args.iface, "--trigger", "LK_Sensors",
                   "--period-us", "300000", "--stale-ms", "10000", "--miss-limit", "100000",
                   "--rt-priority", "80", "--stats-json", ecu_json, "--force", "--quiet"]
    probe_command = [args.latency, args.model, "--can", args.iface, "--trigger", "LK_Sensors",
                     "--steps", str(args.steps), "--period-us", "10000", "--peer-timeout-ms",
                     "5000", "--connect-timeout-ms", "30000", "--rt-priority", "70", "--json",
                     paths["json"], "--csv", paths["csv"], "--svg", paths["svg"], "--force"]
    ecu_log = open(os.path.join(args.work, "ecu.log"), "w")

    def start_ecu():
        print("+ " + " ".join(ecu_command), flush=True)
        return subprocess.Popen(ecu_command, stdout=ecu_log, stderr=subprocess.STDOUT)

    ecu = None if probe_first else start_ecu()
    if probe_first:
        watch = socket.socket(socket.PF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
        watch.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FILTER,
                         struct.pack("=II", SENSORS_ID, 0x7FF))
        watch.bind((args.iface,))
        watch.settimeout(30.0)
    print("+ " + " ".join(probe_command), flush=True)
    probe = subprocess.Popen(probe_command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True)
    if probe_first:
        try:
            watch.recv(16)
            print("the probe's first trigger frame is on the bus: the ECU starts now", flush=True)
        except socket.timeout:
            check(False, "the probe sent its first trigger frame within 30 s")
        watch.close()
        ecu = start_ecu()
    try:
        probe_output, _ = probe.communicate(timeout=100)
        probe_status = probe.returncode
    except subprocess.TimeoutExpired:
        probe.kill()
        probe_output, _ = probe.communicate()
        probe_status = None
    print(probe_output, end="", flush=True)

    ecu.send_signal(signal.SIGTERM)
    try:
        ecu_status = ecu.wait(timeout=10)
    except subprocess.TimeoutExpired:
        ecu.kill()
        ecu_status = ecu.wait()
    ecu_log.close()
    with open(os.path.join(args.work, "ecu.log")) as f:
        print(f.read(), end="", flush=True)

    check(probe_status == 0, "flipnet-latency exit status %s" % probe_status)
    check(ecu_status == 0, "flipnet-ecu exit status %s" % ecu_status)
    if probe_status != 0 or not os.path.exists(paths["json"]):
        return finish()
    with open(paths["json"]) as f:
        j = json.load(f)
    c = j["can"]
    check(j["mode"] == "can" and c["trigger"] == "LK_Sensors", "mode can, trigger LK_Sensors")
    check(c["exchanges"] == args.steps, "%d exchanges sent" % c["exchanges"])
    check(j["steps"] == c["answered"], "steps counted (%d) = frames answered (%d)"
          % (j["steps"], c["answered"]))
    check(c["lost"] == c["exchanges"] - c["answered"], "lost answers counted: %d" % c["lost"])
    check(c["answered"] >= 0.95 * args.steps, "at least 95 %% answered (%d of %d)"
          % (c["answered"], args.steps))
    check(c["method"] == "kernel-stamps" and c["own_frames_missing"] == 0,
          "timed from the kernel stamp of our own frame (%s, %d own frames missing)"
          % (c["method"], c["own_frames_missing"]))
    check(c["missing_kernel_stamps"] == 0 and c["send_failures"] == 0,
          "every frame stamped by the kernel, every send accepted")
    mn, p50, p99, p999, mx = (j[k] for k in ("min_us", "p50_us", "p99_us", "p999_us", "max_us"))
    check(0 < mn <= p50 <= p99 <= p999 <= mx, "0 < min %.1f <= p50 %.1f <= p99 %.1f <= p99.9 %.1f "
          "<= max %.1f us" % (mn, p50, p99, p999, mx))
    fs = c["from_send"]
    print("latency p50 %.1f us p99 %.1f us max %.1f us; from send() p50 %.1f us; %d unexpected "
          "frames" % (p50, p99, mx, fs["p50_us"], c["unexpected_frames"]), flush=True)
    check(j["page_faults"] == 0 and j["heap_calls"] == 0,
          "no page fault (%d) and no heap call (%d) in the measured exchanges"
          % (j["page_faults"], j["heap_calls"]))
    check(j["realtime"]["fifo"] and j["realtime"]["memory_locked"], "probe locked and SCHED_FIFO")
    with open(paths["csv"]) as f:
        rows = [line.strip().split(",") for line in f if line.strip()]
    check(len(rows) == args.steps and all(len(r) == 3 for r in rows),
          "CSV: %d lines of index,latency_ns,from_send_ns" % len(rows))
    answered_rows = [r for r in rows if int(r[1]) >= 0]
    check(len(answered_rows) == c["answered"], "CSV: %d answered rows" % len(answered_rows))
    try:
        root = xml.dom.minidom.parse(paths["svg"]).documentElement.tagName
    except Exception as e:  # any parse error is the failure being checked
        root = "error: %s" % e
    check(root == "svg", "SVG well formed (root %s)" % root)

    if not os.path.exists(ecu_json):
        check(False, "the ECU wrote its summary")
        return finish()
    with open(ecu_json) as f:
        e = json.load(f)
    triggered = e["cycles"] - e["timeout_cycles"]
    print("ECU: %d cycles, %d of them timeout cycles, wake-up max %.1f ms, input age max %.1f ms; "
          "probe: %d connect exchanges, %d warm-up and %d measured exchanges lost, %d unexpected "
          "frames" % (e["cycles"], e["timeout_cycles"], e["wake_latency"]["max_us"] / 1000,
                      e["input_age"]["max_us"] / 1000, c["connect_attempts"], c["warmup_lost"],
                      c["lost"], c["unexpected_frames"]), flush=True)
    # Every answer the probe counts is a triggered cycle; every triggered cycle is one of the
    # probe's trigger frames: a connect exchange (not counted), or a counted one, answered or lost.
    check(triggered >= c["answered_total"], "the ECU ran %d triggered cycles for %d answers"
          % (triggered, c["answered_total"]))
    sent_exchanges = c["answered_total"] + c["warmup_lost"] + c["lost"]
    check(triggered <= sent_exchanges + c["connect_attempts"],
          "the ECU's %d triggered cycles are at most the %d warm-up and measured exchanges + %d "
          "connect exchanges" % (triggered, sent_exchanges, c["connect_attempts"]))
    # Each of the probe's frames reached the ECU's socket unless it was sent before the ECU had
    # opened it, which only a connect exchange can be (one LK_Sensors frame per exchange).
    received = e["frames"]["received"]
    check(c["frames_sent"] - c["connect_attempts"] <= received <= c["frames_sent"] and
          e["frames"]["kernel_rx_drops"] == 0,
          "the ECU received %d of the %d sensor frames sent (%d in connect exchanges), no kernel "
          "drop (%d)" % (received, c["frames_sent"], c["connect_attempts"],
                         e["frames"]["kernel_rx_drops"]))
    check(e["cycles_in_state"]["RUN"] >= c["answered"], "RUN cycles %d >= measured answers %d "
          "(the warm-up of %d exchanges filled the window)" % (e["cycles_in_state"]["RUN"],
                                                                c["answered"], j["warmup"]))
    check(e["frames"]["e2e_rejected"] <= 1, "E2E rejections %d (at most the first frame the "
          "ECU saw, if it opened its socket mid-stream)" % e["frames"]["e2e_rejected"])
    check(e["compute"]["p50_us"] <= p50, "the ECU's compute p50 %.1f us is part of the probe's "
          "%.1f us" % (e["compute"]["p50_us"], p50))
    return finish()


def finish():
    print("latency_hil: %s" % ("PASS" if not failures else "FAIL (%d)" % len(failures)),
          flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

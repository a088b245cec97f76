#!/usr/bin/python3
"""flipnet-latency --can against a real flipnet-ecu --trigger on the vcan bench (run inside
scripts/can-bench.sh; docs/latency.md).

  latency_hil.py --latency FLIPNET_LATENCY --ecu FLIPNET_ECU --model LANE_KEEPING_BLOB --work DIR
                 [--iface vcan0] [--steps 300]

The ECU runs the shipped lane-keeping FlipNet, triggered by LK_Sensors; the probe sends those
frames from the blob's own binding on a 10 ms grid and waits for LK_SteerCmd. Checks: every
exchange is either answered or counted lost, the statistics are ordered and positive, the
interval comes from kernel stamps, no page fault or heap call in the measured exchanges, the CSV
and SVG outputs, and the ECU's own summary agrees (it ran a triggered cycle for every answer,
in RUN for the measured ones, and its compute time is part of what the probe measured).
Exit 0 when every check holds; each failed check is printed.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import xml.dom.minidom

failures = []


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
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    paths = {kind: os.path.join(args.work, "latency." + kind) for kind in ("json", "csv", "svg")}
    ecu_json = os.path.join(args.work, "ecu.json")

    # The ECU first; the probe's connect phase waits for its first answer (starting a process
    # stalls the UML guest for tens of ms). The trigger timeout (300 ms) is far beyond the
    # probe's 10 ms grid, so no timeout cycle sends an actuator frame nobody asked for.
    ecu_command = [args.ecu, "--model", args.model, "--can", args.iface, "--trigger", "LK_Sensors",
                   "--period-us", "300000", "--rt-priority", "80", "--stats-json", ecu_json,
                   "--force", "--quiet"]
    print("+ " + " ".join(ecu_command), flush=True)
    ecu_log = open(os.path.join(args.work, "ecu.log"), "w")
    ecu = subprocess.Popen(ecu_command, stdout=ecu_log, stderr=subprocess.STDOUT)

    probe_command = [args.latency, args.model, "--can", args.iface, "--trigger", "LK_Sensors",
                     "--steps", str(args.steps), "--period-us", "10000", "--peer-timeout-ms",
                     "1000", "--rt-priority", "70", "--json", paths["json"], "--csv", paths["csv"],
                     "--svg", paths["svg"], "--force"]
    print("+ " + " ".join(probe_command), flush=True)
    try:
        probe = subprocess.run(probe_command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, timeout=100)
        probe_status, probe_output = probe.returncode, probe.stdout
    except subprocess.TimeoutExpired as e:
        probe_status, probe_output = None, str(e.output)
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
    check(triggered >= c["answered_total"], "the ECU ran %d triggered cycles for %d answers"
          % (triggered, c["answered_total"]))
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

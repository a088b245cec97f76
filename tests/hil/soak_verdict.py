"""The soak's verdict (ecu_soak.py calls it): the ECU's summary against its own identities, the
record of the ECU's bus against the summary (every cycle accounted for as policy, safe or
missed; the E2E rejections against the peer's own check), each fault (soak_fault_verdict.py), no
leak, and the plant's figures; then the pass/fail line.
"""
import json
import os

from e2e_frames import e2e_p05_crc_ok
from ecu_peer import check, failures, p05_rejections
from soak_fault_verdict import judge_faults
from soak_guest import E2E_DATA_ID, MAX_DELTA, STATES, STATUS_ID, vm_status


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
    # sensor frame, past STALE_MS (ecu_soak.py), so its input is stale and the cycle is a fault).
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
    first_transition_fault = judge_faults(args, task, s, injected, moves, sensors, status,
                                          by_cycle, last_t, miss_step, stale_step)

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

"""Each fault of the soak judged on the record (soak_verdict.py calls it): seen as its kind, RUN
again within the bound. A fault is seen when the ECU went RUN -> DEGRADED for the fault its kind
must show as; a flood, when its frames outnumbered the plant's in its window. A transition for
timing faults alone (a guest stall) is accepted, and the fault's kind then not judged.
"""
import bisect

from e2e_frames import e2e_p05_crc_ok
from ecu_peer import EVENTUALLY_S, TIMING_FAULTS, check
from soak_faults import EXPECTED, KINDS
from soak_guest import E2E_DATA_ID
from soak_recorder import fault_names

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


def judge_faults(args, task, s, injected, moves, sensors, status, by_cycle, last_t, miss_step,
                 stale_step):
    """Checks every fault in `injected` against the transitions (`moves`, from the ECU's log), the
    status frames by cycle and the sensor-id frames on the ECU's bus. Returns the number (from 1)
    of the first judged fault, flood_other aside, in whose window the ECU left RUN (len(injected)
    if none): the leak check counts from it."""
    fr = s["frames"]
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
    return first_transition_fault

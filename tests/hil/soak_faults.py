"""The soak's faults (ecu_soak.py injects them): the five kinds, the fault each must show as in
the ECU's transitions, their durations and the gaps between them, and their random schedule.
"""

KINDS = ("silence", "corruption", "link", "flood_other", "flood_own")
EXPECTED = {"silence": "stale input", "corruption": "E2E failure", "link": "link down",
            "flood_own": "E2E failure"}
# Silence, corruption and link faults outlast the trigger timeout, so a cycle sees them.
DURATION_S = {"silence": (0.8, 2.0), "corruption": (0.8, 2.0), "link": (0.8, 2.0),
              "flood_other": (0.5, 1.5), "flood_own": (0.5, 1.5)}
GAP_S = (0.5, 1.5)  # RUN between faults, after the ECU is back in RUN


def schedule(rng):
    """Endless: rounds of the five kinds in a random order, each with a duration and a gap."""
    while True:
        kinds = list(KINDS)
        rng.shuffle(kinds)
        for kind in kinds:
            yield kind, round(rng.uniform(*DURATION_S[kind]), 3), round(rng.uniform(*GAP_S), 3)

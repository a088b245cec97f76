#!/usr/bin/env bash
# The product's job on a CAN bus: the shipped lane-keeping FlipNet in flipnet-ecu (20 Hz, the
# plant's own dt, so simulated time is wall time) against the lane-keeping plant as its own
# process (flipnet-plant), sensor frames out and steering frames in, E2E-protected both ways.
# Needs a CAN interface: run it through scripts/can-bench.sh (User-Mode Linux where the kernel
# has no CAN), or natively with CAN_BENCH_FD_IF=vcan0. Writes OUT/ecu-summary.json,
# OUT/plant.json and OUT/plant.csv. Usage: scripts/ecu-on-bus.sh BUILD_DIR OUT_DIR [STEPS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$1
out=$2
steps=${3:-100}
iface=${CAN_BENCH_FD_IF:-vcan0}
mkdir -p "$out"
cd "$root"
# The binding, exactly as models/manifest.json exported the blob. (No process substitution: a
# UML guest has no /dev/fd.)
binding_text=$(/usr/bin/python3 - <<'PY'
import json
entry = next(e for e in json.load(open("models/manifest.json"))
             if e["task"] == "lane-keeping" and e["net"] == "flipnet")
args = entry["export_args"]
for i, a in enumerate(args):
    if a in ("--dbc", "--obs", "--act", "--e2e"):
        print(a)
        print(args[i + 1])
PY
)
mapfile -t binding <<< "$binding_text"
ecu=("$build/tools/ecu/flipnet-ecu" --model models/lane-keeping/flipnet.flip --can "$iface"
  --period-us 50000 --rt-priority 80 --status-id 0x700 --stats-json "$out/ecu-summary.json"
  --force)
plant=("$build/tools/plant/flipnet-plant" --plant lane-keeping --can "$iface" --status FLIPNET_Status
  --noise uniform:0.1 --seed 1 --steps "$steps" --runs 1 --json "$out/plant.json" --csv "$out/plant.csv"
  --force "${binding[@]}")
echo "+ ${ecu[*]} &"
"${ecu[@]}" &
ecu_pid=$!
trap 'kill -TERM $ecu_pid 2> /dev/null || true' EXIT
echo "+ ${plant[*]}"
"${plant[@]}"
kill -TERM "$ecu_pid"
wait "$ecu_pid"
trap - EXIT
echo "summary JSON: $out/ecu-summary.json; the plant's run: $out/plant.json, $out/plant.csv"

#!/usr/bin/env bash
# The main job: installs what is missing and builds. It checks that the shipped lane-keeping
# FlipNet blob is what the exporter makes from its checkpoint. Then it runs the blob in
# flipnet-ecu on a CAN bus against the lane-keeping plant as a separate process: 20 Hz, 5 s of
# simulated driving, in User-Mode Linux where the kernel has no CAN (scripts/can-bench.sh). It
# prints the ECU's cycles, deadline misses, state history and latencies, and the run's cost and
# action fluctuation next to flipnet-sim's in-process figures for the same seed. Summary JSON:
# build/demo/ecu-summary.json (docs/ecu.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ -z "${FLIPNET_BUILD_DIR:-}" ] || { echo "demo.sh: FLIPNET_BUILD_DIR is not used: the demo" \
  "builds in build/, the host preset's folder (CMakePresets.json); unset it" >&2; exit 2; }
build=$root/build
out=$build/demo
"$root/scripts/setup.sh"
cd "$root"
# The host preset's tree, only the four programs the demo runs (build preset demo).
cmake --preset host > /dev/null
CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)} cmake --build --preset demo
mkdir -p "$out"

# 1. The blob is the checkpoint, exported with the manifest's flags (its CAN binding included).
mapfile -t export_args < <(/usr/bin/python3 -c '
import json
e = next(e for e in json.load(open("models/manifest.json"))
         if e["task"] == "lane-keeping" and e["net"] == "flipnet")
print("\n".join(e["export_args"]))')
export_cmd=("${build#$root/}/tools/export/flipnet-export" models/lane-keeping/flipnet.pt
  -o "${out#$root/}/flipnet.flip" --force "${export_args[@]}")
echo "+ ${export_cmd[*]}"
"${export_cmd[@]}"
if cmp -s "$out/flipnet.flip" models/lane-keeping/flipnet.flip; then
  echo "blob is byte-identical to models/lane-keeping/flipnet.flip"
else
  echo "warning: the exported blob differs from models/lane-keeping/flipnet.flip" >&2
fi
"$build/tools/export/flipnet-export" --inspect models/lane-keeping/flipnet.flip | grep -A12 "CAN binding" || true

# 2. The ECU on the bus against the plant process.
steps=100
echo
echo "+ scripts/can-bench.sh -- scripts/ecu-on-bus.sh ${build#$root/} ${out#$root/} $steps"
"$root/scripts/can-bench.sh" --timeout 240 -- "$root/scripts/ecu-on-bus.sh" "$build" "$out" "$steps"

# 3. The same run in process, for comparison.
echo
sim_cmd=("${build#$root/}/tools/sim/flipnet-sim" --model models/lane-keeping/flipnet.flip
  --plant lane-keeping --noise uniform:0.1 --seed 1 --steps "$steps" --runs 1 --force
  --json "${out#$root/}/sim.json")
echo "+ ${sim_cmd[*]}"
"${sim_cmd[@]}"
/usr/bin/python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
bus, sim = json.load(open(out + "/plant.json")), json.load(open(out + "/sim.json"))
ecu = json.load(open(out + "/ecu-summary.json"))
print("on the bus: cost %.5f, action fluctuation %.5f; in process: cost %.5f, action fluctuation "
      "%.5f" % (bus["cost"], bus["action_fluctuation"], sim["cost"], sim["action_fluctuation"]))
print("ECU: %d cycles, %d deadline misses, %d skipped periods, states %s, compute p99 %.0f us"
      % (ecu["cycles"], ecu["deadline_misses"], ecu["skipped_periods"],
         " -> ".join(["INIT"] + [t["to"] for t in ecu["transitions"]]), ecu["compute"]["p99_us"]))
PY

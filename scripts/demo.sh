#!/usr/bin/env bash
# The main job: installs what is missing, builds, exports the shipped double-integrator FlipNet
# checkpoint to a blob (byte-identical to the shipped one), then flies it in closed loop against
# the plant in flipnet-sim, side by side with its MLP baseline over noise levels, and prints the
# comparison: cost (lower is better) and action fluctuation (docs/simulation.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FLIPNET_BUILD_DIR:-$root/build}
model=$root/models/double-integrator
out=$build/demo
"$root/scripts/setup.sh"
"$root/scripts/build.sh" -DFLIPNET_BUILD_TESTS=OFF
mkdir -p "$out"
cd "$root"
export_cmd=("${build#$root/}/tools/export/flipnet-export" models/double-integrator/flipnet.pt
  -o "${out#$root/}/flipnet.flip" --force --fft 2d --activation gelu --window-order newest-first
  --window-pad first)
echo "+ ${export_cmd[*]}"
"${export_cmd[@]}"
if cmp -s "$out/flipnet.flip" "$model/flipnet.flip"; then
  echo "blob is byte-identical to models/double-integrator/flipnet.flip"
else
  echo "warning: the exported blob differs from models/double-integrator/flipnet.flip" >&2
fi
"$build/tools/export/flipnet-export" --inspect "$out/flipnet.flip" | sed -n '1,12p'
sim_cmd=("${build#$root/}/tools/sim/flipnet-sim" --model "${out#$root/}/flipnet.flip"
  --baseline models/double-integrator/mlp.flip --plant double-integrator --noise uniform:0
  --sweep 0,0.05,0.1,0.2,0.3 --runs 20 --seed 1 --force --json "${out#$root/}/double-integrator.json")
echo "+ ${sim_cmd[*]}"
"${sim_cmd[@]}"
echo "(cost: mean stage cost, lower is better; AF: mean |action change| per step; ratios MLP/FlipNet AF and FlipNet/MLP cost)"
"${sim_cmd[@]:0:5}" --plant double-integrator --noise uniform:0.1 --seed 1 --force --quiet \
  --svg "${out#$root/}/double-integrator.svg"
echo "one run at noise 0.1, states and both networks' actions: ${out#$root/}/double-integrator.svg"

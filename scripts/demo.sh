#!/usr/bin/env bash
# The main job: installs what is missing, builds, exports the shipped double-integrator FlipNet
# checkpoint to a blob, checks it is byte-identical to the shipped blob, and replays the recorded
# closed-loop observation stream through the runtime, printing actions and per-step time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FLIPNET_BUILD_DIR:-$root/build}
model=$root/models/double-integrator
out=$build/demo
"$root/scripts/setup.sh"
"$root/scripts/build.sh" -DFLIPNET_BUILD_TESTS=OFF
mkdir -p "$out"
export_cmd=("$build/tools/export/flipnet-export" "$model/flipnet.pt" -o "$out/flipnet.flip" --force
  --fft 2d --activation gelu --window-pad first)
echo "+ ${export_cmd[*]#$root/}"
(cd "$root" && "${export_cmd[@]/$root\//}")
if cmp -s "$out/flipnet.flip" "$model/flipnet.flip"; then
  echo "blob is byte-identical to models/double-integrator/flipnet.flip"
else
  echo "warning: the exported blob differs from models/double-integrator/flipnet.flip" >&2
fi
"$build/tools/export/flipnet-export" --inspect "$out/flipnet.flip" | sed -n '1,16p'
echo "+ flipnet-replay flipnet.flip --input models/double-integrator/observations.csv"
"$build/tools/replay/flipnet-replay" "$out/flipnet.flip" --input "$model/observations.csv" \
  --output "$out/actions.csv" --force
echo "first and last actions (acceleration command, m/s^2):"
paste -d' ' <(grep -v '^#' "$model/observations.csv") "$out/actions.csv" |
  awk 'NR<=5 || NR>295 {printf "  step %3d  observation %-24s action %s\n", NR-1, $1, $2}'
paste -d, "$out/actions.csv" "$model/expected_actions.csv" |
  awk -F, '{d=$1-$2; if (d<0) d=-d; if (d>m) m=d} END {printf "max |runtime - PyTorch| over %d steps: %.3g\n", NR, m}'

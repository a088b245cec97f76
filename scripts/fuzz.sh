#!/usr/bin/env bash
# Builds the libFuzzer targets (`cmake --preset fuzz`: clang-14, ASan + UBSan, build-fuzz/) and
# runs each for a fixed time, two at a time; a crash, hang, leak or sanitizer report fails it and
# leaves the input in build-fuzz/tests/fuzz/findings/. docs/fuzzing.md says how to run for hours.
# Usage: scripts/fuzz.sh [--seconds N]   (default 30 per target)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=30
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds)
      [[ ${2:-} =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: --seconds needs a positive whole number" >&2; exit 2; }
      seconds=$2
      shift ;;
    *) echo "fuzz.sh: unknown option '$1' (known: --seconds N)" >&2; exit 2 ;;
  esac
  shift
done
cd "$root"
start=$(date +%s)
cmake --preset fuzz -DFLIPNET_FUZZ_SECONDS="$seconds" > /dev/null
cmake --build --preset fuzz -j "$(nproc)"
built=$(date +%s)
ctest --preset fuzz
echo "fuzz.sh: built in $((built - start)) s, ran $(ls build-fuzz/tests/fuzz | grep -c '^fuzz-') targets" \
  "for $seconds s each in $(( $(date +%s) - built )) s"

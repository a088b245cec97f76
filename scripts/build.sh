#!/usr/bin/env bash
# Configures and builds flipnet-rt into build/ (or $FLIPNET_BUILD_DIR). Extra arguments go to
# CMake's configure step, e.g. scripts/build.sh -DFLIPNET_SANITIZE=ON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FLIPNET_BUILD_DIR:-$root/build}
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)"

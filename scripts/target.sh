#!/usr/bin/env bash
# Builds flipnet-rt for an ECU target and runs its tests on the target's architecture under
# qemu-user (docs/targets.md). Installs what it needs first (scripts/setup.sh --target).
# Usage: scripts/target.sh aarch64|armhf [--static] [--no-test]
#   --static   FLIPNET_STATIC_FIRMWARE: programs that need no shared library but glibc's
#   --no-test  configure and build only
# The build is the CMake preset of that name (CMakePresets.json), in build-<preset>/. With
# FLIPNET_HOST_EXPORT=path the tests use that host flipnet-export instead of building one.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 1 ] || { echo "usage: scripts/target.sh aarch64|armhf [--static] [--no-test]" >&2; exit 2; }
target=$1
shift
case "$target" in
  aarch64 | armhf) ;;
  *) echo "target.sh: unknown target '$target' (known: aarch64, armhf)" >&2; exit 2 ;;
esac
preset=$target
setup_args=(--target "$target")
run_tests=1
for arg in "$@"; do
  case "$arg" in
    --static) preset=$target-static setup_args+=(--static) ;;
    --no-test) run_tests=0 ;;
    *) echo "target.sh: unknown option '$arg' (known: --static, --no-test)" >&2; exit 2 ;;
  esac
done
"$root/scripts/setup.sh" "${setup_args[@]}"
cd "$root"
configure_args=()
[ -z "${FLIPNET_HOST_EXPORT:-}" ] || configure_args+=("-DFLIPNET_HOST_EXPORT=$FLIPNET_HOST_EXPORT")
start=$SECONDS
cmake --preset "$preset" "${configure_args[@]}" > /dev/null
cmake --build --preset "$preset" -j "$(nproc)"
echo "target.sh: $preset built in $((SECONDS - start)) s; size report: build-$preset/size-report.md"
if [ "$run_tests" = 1 ]; then
  start=$SECONDS
  ctest --preset "$preset" -j "$(nproc)"
  echo "target.sh: $preset tests passed in $((SECONDS - start)) s"
fi

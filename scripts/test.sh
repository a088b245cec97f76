#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test with CTest; then
# cross-builds for the ECU targets and runs their tests under qemu-user (aarch64 with the static
# firmware, armhf; docs/targets.md); then builds again with AddressSanitizer and
# UndefinedBehaviorSanitizer and runs every test once more.
# Usage: scripts/test.sh [--no-targets] [--no-sanitize]   (CI runs all of it)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sanitize=1
targets=1
for arg in "$@"; do
  case "$arg" in
    --no-sanitize) sanitize=0 ;;
    --no-targets) targets=0 ;;
    *) echo "test.sh: unknown option '$arg' (known: --no-targets, --no-sanitize)" >&2; exit 2 ;;
  esac
done
"$root/scripts/setup.sh"
# setup.sh installed the CAN bench (User-Mode Linux): from here a HIL test that cannot boot it
# fails instead of skipping.
export CAN_BENCH_REQUIRED=1
build=${FLIPNET_BUILD_DIR:-$root/build}
FLIPNET_BUILD_DIR=$build "$root/scripts/build.sh" -DFLIPNET_WERROR=ON -DFLIPNET_BUILD_TESTS=ON
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
if [ "$targets" = 1 ]; then
  # The target's tests export their blobs with the host's flipnet-export just built.
  export FLIPNET_HOST_EXPORT=$build/tools/export/flipnet-export
  "$root/scripts/target.sh" aarch64 --static
  "$root/scripts/target.sh" armhf
fi
if [ "$sanitize" = 1 ]; then
  # GCC's -Wmaybe-uninitialized misfires inside libstdc++ under the sanitizers: no -Werror here.
  FLIPNET_BUILD_DIR=$build-sanitize "$root/scripts/build.sh" -DFLIPNET_SANITIZE=ON \
    -DFLIPNET_BUILD_TESTS=ON
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$build-sanitize" --output-on-failure -j "$(nproc)" -E '^style\.'
fi

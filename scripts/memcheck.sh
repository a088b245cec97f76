#!/usr/bin/env bash
# Runs the tests of runtime/ (its unit tests, the CAN codec's and the control loop's) under
# valgrind memcheck: any invalid read or write, use of uninitialised memory, or leak fails it.
# Usage: scripts/memcheck.sh [BUILD_DIR]   (default build/, built with tests; docs/hardening.md)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
command -v valgrind > /dev/null || { echo "memcheck.sh: valgrind is not installed (scripts/setup.sh --hardening)" >&2; exit 2; }
# valgrind puts its own malloc in place of the test's heap-call counter (ports/linux/
# heap_call_counter.cc), so the two tests proving that the counter sees a call cannot pass here;
# the "allocates nothing" tests then prove nothing either: they are proven in the plain and ASan runs.
runs=(
  "tests/runtime/test_runtime|~The allocation counter catches KISS FFT's internal mallocs"
  "tests/can/test_can|"
  "tests/control/test_control|~the allocation counter does see an allocation"
)
log_dir=$build/memcheck
mkdir -p "$log_dir"
run_one() {
  local binary=${1%%|*} filter=${1#*|} name log start
  name=$(basename "$binary")
  log=$log_dir/$name.log
  start=$(date +%s)
  local args=()
  [ -n "$filter" ] && args+=("$filter")
  # A bound, so that a test that stalls under valgrind's one-thread-at-a-time scheduler fails
  # the stage instead of holding CI (a spinning two-thread test once did).
  if timeout --kill-after=30 900 valgrind --tool=memcheck --error-exitcode=99 --leak-check=full \
      --errors-for-leak-kinds=definite,indirect -q \
      "$build/$binary" "${args[@]}" > "$log" 2>&1; then
    echo "memcheck.sh: $name clean in $(( $(date +%s) - start )) s ($(tail -n 2 "$log" | head -n 1))"
  else
    local status=$?
    [ "$status" = 124 ] && echo "memcheck.sh: $name timed out under valgrind (900 s)" >&2
    echo "memcheck.sh: $name FAILED under valgrind (exit $status) after $(( $(date +%s) - start )) s:" >&2
    tail -n 40 "$log" >&2
    return 1
  fi
}
export -f run_one
export build log_dir
start=$(date +%s)
printf '%s\n' "${runs[@]}" | xargs -d '\n' -P "$(nproc)" -I{} bash -c 'run_one "$@"' _ {}
echo "memcheck.sh: all clean in $(( $(date +%s) - start )) s"

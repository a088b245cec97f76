#!/usr/bin/env bash
# Proves scripts/can-bench.sh carries the command's exit status and output out of UML (whose own
# exit status does not), runs it in the caller's directory and brings up both interfaces with the
# right MTUs. Exit 77 (SKIP) only when the bench finds no CAN stack at all.
set -uo pipefail
bench=$1
out=$(mktemp)
trap 'rm -f "$out"' EXIT
cd "$(dirname "$bench")"
"$bench" --timeout 120 -- sh -c 'echo "mode=$CAN_BENCH_MODE dir=$PWD";
  echo "fd_mtu=$(cat /sys/class/net/$CAN_BENCH_FD_IF/mtu)";
  echo "classic_mtu=$(cat /sys/class/net/$CAN_BENCH_CLASSIC_IF/mtu)"; echo to-stderr >&2; exit 7' \
  > "$out" 2>&1
rc=$?
cat "$out"
[ "$rc" = 77 ] && exit 77
fail() { echo "bench_self_test: $*" >&2; exit 1; }
[ "$rc" = 7 ] || fail "exit status $rc, expected the command's 7"
grep -Eq "^mode=(uml|native) dir=$PWD\$" "$out" || fail "mode or directory line missing"
grep -q '^fd_mtu=72$' "$out" || fail "FD interface MTU is not 72"
grep -q '^classic_mtu=16$' "$out" || fail "classic interface MTU is not 16"
grep -q '^to-stderr$' "$out" || fail "the command's stderr is missing"
echo "bench_self_test: ok"

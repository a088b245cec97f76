#!/usr/bin/env bash
# Runs one command on a real Linux CAN stack with two virtual CAN interfaces up: an FD one
# (MTU 72) and a classic one (MTU 16). By default inside User-Mode Linux (UML) with the host's
# file system as its root, so the command runs the host's binaries unchanged; natively when UML
# is missing and the host kernel has vcan. See docs/can-bench.md.
#
# Usage: scripts/can-bench.sh [--timeout SECONDS] [--log FILE] [--uml | --native] [--] COMMAND...
#   --timeout  whole run, boot included (default 180); the run is killed after it
#   --log      also copy the command's output to FILE
#   --uml / --native  force a mode (CAN_BENCH_MODE=uml|native does the same)
# Environment: CAN_BENCH_UML (another UML kernel), CAN_BENCH_UML_MEM (default 256M),
#   CAN_BENCH_KEEP=1 (keep the work directory: init script, UML console, logs).
# The command sees CAN_BENCH_MODE (uml|native), CAN_BENCH_FD_IF and CAN_BENCH_CLASSIC_IF (vcan0
# and vcan1 in UML; unique names natively, so parallel runs on one host do not collide).
# Exit status: the command's; 124 timeout; 77 no CAN stack at all (CTest's SKIP), or 125 with
# CAN_BENCH_REQUIRED=1; 125 the bench itself failed.
set -uo pipefail

timeout_s=180
log_copy=
mode=${CAN_BENCH_MODE:-auto}
while [ $# -gt 0 ]; do
  case "$1" in
    --timeout) timeout_s=$2; shift 2 ;;
    --log) log_copy=$2; shift 2 ;;
    --uml) mode=uml; shift ;;
    --native) mode=native; shift ;;
    --) shift; break ;;
    -*) echo "can-bench: unknown option '$1'" >&2; exit 125 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "can-bench: no command (usage: can-bench.sh [options] -- CMD...)" >&2; exit 125; }

say() { echo "can-bench: $*" >&2; }
now_ms() { echo $((${EPOCHREALTIME/./} / 1000)); }
seconds_since() {
  local ms=$(($(now_ms) - $1))
  printf '%d.%01d' $((ms / 1000)) $((ms % 1000 / 100))
}

# UML: the Debian kernel and its module tree for the same version.
uml_kernel=${CAN_BENCH_UML:-$(command -v linux.uml || true)}
[ -x "$uml_kernel" ] || uml_kernel=
uml_modules=
if [ -n "$uml_kernel" ]; then
  version=$("$uml_kernel" --version 2> /dev/null | head -n1)
  [ -f "/usr/lib/uml/modules/$version/kernel/net/can/can.ko" ] &&
    uml_modules=/usr/lib/uml/modules/$version
fi

# Native vcan needs the module and the right to create links; the probe leaves nothing behind.
native_has_vcan() {
  command -v ip > /dev/null || return 1
  modprobe -q vcan 2> /dev/null || true
  local probe=cbprobe$$
  ip link add dev "$probe" type vcan 2> /dev/null || return 1
  ip link del dev "$probe" 2> /dev/null
}

# No CAN stack is a skip (77) for a developer's ctest; with CAN_BENCH_REQUIRED=1 (scripts/test.sh,
# which installs the bench, so CI) it is a failure: a HIL test must not pass by not running.
skip() {
  if [ "${CAN_BENCH_REQUIRED:-0}" = 1 ]; then
    say "FAIL (CAN_BENCH_REQUIRED=1): $*"
    exit 125
  fi
  say "SKIP: $*"
  exit 77
}

if [ "$mode" = auto ]; then
  if [ -n "$uml_modules" ]; then
    mode=uml
  elif native_has_vcan; then
    mode=native
  else
    skip "no CAN stack: no User-Mode Linux with CAN modules (apt-get install" \
      "user-mode-linux) and the host kernel ($(uname -r)) has no vcan"
  fi
fi
case "$mode" in
  uml) [ -n "$uml_modules" ] || skip "--uml, but no linux.uml with CAN modules" ;;
  native) native_has_vcan || skip "--native, but 'ip link add type vcan' fails here" ;;
  *) say "unknown mode '$mode' (uml, native or auto)"; exit 125 ;;
esac

work=$(mktemp -d "${TMPDIR:-/tmp}/can-bench.XXXXXX") || exit 125
fd_if=vcan0
classic_if=vcan1
if [ "$mode" = native ]; then
  fd_if=cbfd$$
  classic_if=cbcl$$
fi
cleanup() {
  if [ "$mode" = native ]; then
    ip link del dev "$fd_if" 2> /dev/null
    ip link del dev "$classic_if" 2> /dev/null
  fi
  if [ -n "${CAN_BENCH_KEEP:-}" ]; then
    say "kept $work (init, console, setup.log, log)"
  else
    rm -rf "$work"
  fi
}
trap cleanup EXIT

# Both modes: the interfaces, in one `ip -batch` (every process costs ~0.5 s to start in UML).
# The MTU is set after creation: Linux 6.1 gives every new vcan MTU 72 and ignores
# `ip link add ... mtu 16`.
cat > "$work/interfaces.ip" << EOF
link set dev lo up
link add dev $fd_if type vcan
link set dev $fd_if mtu 72
link set dev $fd_if up
link add dev $classic_if type vcan
link set dev $classic_if mtu 16
link set dev $classic_if up
EOF
mtu_check="read -r mtu < /sys/class/net/$classic_if/mtu && [ \"\$mtu\" = 16 ]"
# sch_netem and sch_tbf let tests hold frames in a qdisc (ENOBUFS, EAGAIN).
modules="can-raw vcan sch_netem sch_tbf"

start=$(now_ms)
command_text=$(printf '%q ' "$@")
if [ "$mode" = native ]; then
  say "native: host kernel $(uname -r) has vcan; interfaces $fd_if (FD) and $classic_if (classic)"
  modprobe -q -a $modules 2> /dev/null || true
  { ip -batch "$work/interfaces.ip" && eval "$mtu_check"; } > "$work/setup.log" 2>&1 ||
    { cat "$work/setup.log" >&2; say "could not create the interfaces"; exit 125; }
  CAN_BENCH_MODE=native CAN_BENCH_FD_IF=$fd_if CAN_BENCH_CLASSIC_IF=$classic_if \
    timeout --kill-after=5 "$timeout_s" "$@" < /dev/null > "$work/log" 2>&1
  rc=$?
  cat "$work/log"
else
  say "UML: $uml_kernel $version, interfaces $fd_if (FD) and $classic_if (classic)" \
    "(host kernel $(uname -r))"
  # modprobe finds the UML modules (and their order) through a root of our own.
  mkdir -p "$work/modules/lib/modules" && ln -s "$uml_modules" "$work/modules/lib/modules/$version"
  # PID 1 inside UML: same environment, same directory, result through files, and a power-off
  # on every path (a PID 1 that returns panics the guest; one that hangs holds it to the timeout).
  {
    echo '#!/bin/bash'
    echo 'finish() { sync; poweroff -f; echo o > /proc/sysrq-trigger; }'
    echo 'trap finish EXIT'
    for name in $(compgen -e); do
      case "$name" in PWD | OLDPWD | SHLVL | _ | BASH_ENV | ENV | SHELLOPTS | BASHOPTS) continue ;; esac
      printf 'export %s=%q\n' "$name" "${!name}"
    done
    echo "export PATH=/usr/sbin:/sbin:\$PATH"
    echo "export CAN_BENCH_MODE=uml CAN_BENCH_FD_IF=$fd_if CAN_BENCH_CLASSIC_IF=$classic_if"
    printf 'work=%q\n' "$work"
    echo '{'
    echo '  mount -t proc proc /proc && mount -t sysfs sysfs /sys &&'
    echo "  modprobe -d \"\$work/modules\" -a $modules &&"
    echo "  ip -batch \"\$work/interfaces.ip\" && $mtu_check"
    echo '} > "$work/setup.log" 2>&1 || { echo 125 > "$work/rc"; exit; }'
    echo 'echo $((${EPOCHREALTIME/./} / 1000)) > "$work/started"'
    printf 'cd %q || { echo 125 > "$work/rc"; exit; }\n' "$PWD"
    echo "$command_text < /dev/null > \"\$work/log\" 2>&1"
    echo 'echo $? > "$work/rc.part" && mv "$work/rc.part" "$work/rc"'
  } > "$work/init"
  chmod +x "$work/init"
  # timeout signals its whole process group, so UML's helper processes end with it.
  # pty.legacy_count=0: registering 256 BSD ptys takes UML ~6 s of a ~9 s boot; none is used.
  timeout --kill-after=5 "$timeout_s" "$uml_kernel" mem="${CAN_BENCH_UML_MEM:-256M}" \
    rootfstype=hostfs rw init="$work/init" uml_dir="$work/uml" con=null con0=fd:0,fd:1 \
    ssl=null pty.legacy_count=0 < /dev/null > "$work/console" 2>&1
  uml_rc=$?
  [ -f "$work/log" ] && cat "$work/log"
  if [ -f "$work/rc" ]; then
    rc=$(cat "$work/rc")
    if [ "$rc" = 125 ] && [ ! -f "$work/started" ]; then
      cat "$work/setup.log" >&2
      say "set-up inside UML failed (above)"
    fi
  elif [ "$uml_rc" = 124 ] || [ "$uml_rc" = 137 ]; then
    rc=124
  else
    tail -n 20 "$work/console" >&2
    say "UML ended (status $uml_rc) without the command's result; its console is above"
    rc=125
  fi
  [ -f "$work/started" ] && say "UML up with CAN in $(($(cat "$work/started") - start)) ms"
fi
[ -n "$log_copy" ] && [ -f "$work/log" ] && cp "$work/log" "$log_copy"
[ "$rc" = 124 ] && say "TIMEOUT: the command did not finish within ${timeout_s} s"
say "$mode run of '$command_text' exited $rc after $(seconds_since "$start") s"
exit "$rc"

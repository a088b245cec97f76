#!/usr/bin/env bash
# Static analysis of runtime/ and ports/: clang-tidy 14 with the checks of .clang-tidy, then
# cppcheck with the options below (docs/static-analysis.md). Every finding fails the run; each is
# printed as file:line:col.
# Usage: scripts/static-analysis.sh [BUILD_DIR]   (default build-analysis; CI runs it as is)
#   BUILD_DIR only needs a compile_commands.json; a missing one is configured here (runtime and
#   port only: no tools, tests or benchmarks; nothing is compiled, as no header is generated).
# Environment: JOBS (default 2), CLANG_TIDY (default clang-tidy-14), CPPCHECK (default cppcheck).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-analysis}
jobs=${JOBS:-2}
clang_tidy=${CLANG_TIDY:-clang-tidy-14}
cppcheck=${CPPCHECK:-cppcheck}
for tool in "$clang_tidy" "$cppcheck" python3; do
  command -v "$tool" > /dev/null ||
    { echo "static-analysis.sh: $tool not found (scripts/setup.sh installs it)" >&2; exit 2; }
done

if [ ! -f "$build/compile_commands.json" ]; then
  if [ -f "$build/CMakeCache.txt" ]; then
    # Not ours to reconfigure: another build dir configured without the export.
    echo "static-analysis.sh: $build has no compile_commands.json; configure it with" \
         "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON, or give no BUILD_DIR" >&2
    exit 2
  fi
  echo "static-analysis.sh: configuring $build"
  mkdir -p "$build"
  cmake -S "$root" -B "$build" -DFLIPNET_BUILD_TESTS=OFF -DFLIPNET_BUILD_TOOLS=OFF \
        -DFLIPNET_BUILD_MICROBENCH=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
fi

# A compilation database of runtime/ and ports/ only, so both tools see exactly those sources
# with the build's flags, whatever else BUILD_DIR builds (tools, tests).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$build/compile_commands.json" "$root" "$work/compile_commands.json" <<'EOF'
import json, os, sys
db, root, out = sys.argv[1], os.path.realpath(sys.argv[2]), sys.argv[3]
keep = []
for entry in json.load(open(db)):
    path = os.path.realpath(os.path.join(entry["directory"], entry["file"]))
    if os.path.relpath(path, root).split(os.sep)[0] in ("runtime", "ports"):
        keep.append(entry)
json.dump(keep, open(out, "w"), indent=1)
EOF
python3 -c 'import json,sys; print("\n".join(e["file"] for e in json.load(open(sys.argv[1]))))' \
  "$work/compile_commands.json" | sort -u > "$work/files"
# Sources the build does not compile here (AVX kernels on a non-x86 host) cannot be analysed.
skipped=$(cd "$root" && find runtime ports -name '*.cc' | sort | while read -r f; do
  grep -qx "$root/$f" "$work/files" || printf ' %s' "$f"
done)
[ -z "$skipped" ] || echo "static-analysis.sh: not compiled by this build, not analysed:$skipped"
count=$(wc -l < "$work/files")
[ "$count" -gt 0 ] || { echo "static-analysis.sh: no runtime/ or ports/ source in $build" >&2; exit 2; }

status=0
elapsed() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'; }

# clang-tidy: one process per file, $jobs at a time, each file's output kept apart; a header's
# finding is reported once even when several files include it.
echo "== clang-tidy ($("$clang_tidy" --version | sed -n 's/.*LLVM version \([0-9.]*\).*/\1/p')," \
     "$count files, $jobs jobs)"
start=$EPOCHREALTIME
mkdir "$work/tidy"
tidy_rc=0
# shellcheck disable=SC2016
xargs -a "$work/files" -P "$jobs" -I{} sh -c \
  'out="$2/$(echo "$3" | tr / _).log"; "$1" -p "$4" --quiet "$3" > "$out" 2>&1 || echo "$3" >> "$2/failed"' \
  _ "$clang_tidy" "$work/tidy" {} "$work" || tidy_rc=$?
cat "$work"/tidy/*.log | grep -E '^[^ ]+:[0-9]+:[0-9]+: (warning|error):' | sort -u > "$work/tidy.findings" || true
tidy_time=$(elapsed "$start")
if [ -s "$work/tidy.findings" ] || [ -f "$work/tidy/failed" ] || [ "$tidy_rc" != 0 ]; then
  sed "s|^$root/||" "$work/tidy.findings"
  if [ ! -s "$work/tidy.findings" ]; then
    # Failed without a finding (a compile error, a bad option): show what it said.
    while read -r f; do cat "$work/tidy/$(echo "$f" | tr / _).log"; done < "$work/tidy/failed"
  fi
  echo "clang-tidy: $(wc -l < "$work/tidy.findings") finding(s)"
  status=1
else
  echo "clang-tidy: clean"
fi
echo "clang-tidy: ${tidy_time} s wall"

# cppcheck: warning, style, performance and portability (not information: it reports only that
# system headers were not followed). Only runtime/ and ports/ sources, and the headers of this
# tree they include, are reported: findings in /usr (Eigen, KISS FFT, the C library) are not.
# One process, no build dir: with either, cppcheck 2.10 reports whole-program (CTU) findings
# past their inline suppressions; it takes seconds anyway. Suppressions carry their reason: on
# the line (inline) or in .cppcheck-suppressions (whole message ids).
echo "== cppcheck ($("$cppcheck" --version | sed 's/^Cppcheck //'), $count files, 1 job)"
start=$EPOCHREALTIME
cppcheck_rc=0
"$cppcheck" --project="$work/compile_commands.json" --enable=warning,style,performance,portability \
  --std=c++17 --library=posix --inline-suppr --suppressions-list="$root/.cppcheck-suppressions" \
  --error-exitcode=1 --quiet --suppress='*:/usr/*' \
  --template='{file}:{line}:{column}: {severity}: {message} [{id}]' 2> "$work/cppcheck.log" ||
  cppcheck_rc=$?
cppcheck_time=$(elapsed "$start")
if [ "$cppcheck_rc" != 0 ] || [ -s "$work/cppcheck.log" ]; then
  sed "s|^$root/||" "$work/cppcheck.log"
  echo "cppcheck: $(grep -cE '^[^ ]+:[0-9]+:[0-9]+: ' "$work/cppcheck.log" || true) finding(s)"
  status=1
else
  echo "cppcheck: clean"
fi
echo "cppcheck: ${cppcheck_time} s wall"

[ "$status" = 0 ] && echo "static-analysis.sh: clean" || echo "static-analysis.sh: FAILED" >&2
exit "$status"

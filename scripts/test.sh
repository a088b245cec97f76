#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test with CTest; then the
# hardening stages (docs/hardening.md): static analysis of runtime/ and ports/, runtime/'s tests
# under valgrind memcheck, and each libFuzzer target for a fixed time; then cross-builds the
# aarch64 static firmware and runs its tests under qemu-user (docs/targets.md); then builds again
# with AddressSanitizer and UndefinedBehaviorSanitizer and runs every test once more. Each
# stage's time is printed at the end.
# Usage: scripts/test.sh [--no-targets] [--armhf] [--no-hardening] [--no-sanitize]
#   (CI runs it without options; --armhf adds the armhf cross build, ~13 min, which does not fit
#   in CI's 45 minutes beside the hardening stages: docs/targets.md)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sanitize=1
targets=1
armhf=0
hardening=1
for arg in "$@"; do
  case "$arg" in
    --no-sanitize) sanitize=0 ;;
    --no-targets) targets=0 ;;
    --armhf) armhf=1 ;;
    --no-hardening) hardening=0 ;;
    *) echo "test.sh: unknown option '$arg' (known: --no-targets, --armhf, --no-hardening," \
         "--no-sanitize)" >&2
       exit 2 ;;
  esac
done
stages=()
stage_start=$(date +%s)
stage_done() {
  local now
  now=$(date +%s)
  stages+=("$(printf '%-28s %5d s' "$1" $((now - stage_start)))")
  stage_start=$now
}
trap 'printf "test.sh: %s\n" "${stages[@]}"' EXIT

setup_args=()
# The hardening tools include clang-14 and its sanitizer runtimes, which the sanitizer stage uses.
if [ "$hardening" = 1 ] || [ "$sanitize" = 1 ]; then setup_args+=(--hardening); fi
"$root/scripts/setup.sh" "${setup_args[@]}"
stage_done setup
# setup.sh installed the CAN bench (User-Mode Linux): from here a HIL test that cannot boot it
# fails instead of skipping.
export CAN_BENCH_REQUIRED=1
build=${FLIPNET_BUILD_DIR:-$root/build}
FLIPNET_BUILD_DIR=$build "$root/scripts/build.sh" -DFLIPNET_WERROR=ON -DFLIPNET_BUILD_TESTS=ON
stage_done "host build"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
stage_done "host tests"
if [ "$hardening" = 1 ]; then
  "$root/scripts/static-analysis.sh"
  stage_done "static analysis"
  "$root/scripts/memcheck.sh" "$build"
  stage_done "valgrind memcheck"
  "$root/scripts/fuzz.sh" --seconds 30
  stage_done "fuzz (30 s per target)"
fi
if [ "$targets" = 1 ]; then
  # The target's tests export their blobs with the host's flipnet-export just built.
  export FLIPNET_HOST_EXPORT=$build/tools/export/flipnet-export
  "$root/scripts/target.sh" aarch64 --static
  stage_done "aarch64 static firmware"
  if [ "$armhf" = 1 ]; then
    "$root/scripts/target.sh" armhf
    stage_done "armhf"
  fi
fi
if [ "$sanitize" = 1 ]; then
  # The host-sanitize preset: clang-14 with ASan + UBSan, in build-sanitize/ (docs/hardening.md).
  cd "$root"
  cmake --preset host-sanitize > /dev/null
  cmake --build --preset host-sanitize -j "$(nproc)"
  ctest --preset host-sanitize -j "$(nproc)"
  stage_done "ASan + UBSan build and tests"
fi

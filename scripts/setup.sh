#!/usr/bin/env bash
# Installs everything flipnet-rt needs to build and test on Debian 12, from Debian's archive.
# Idempotent: packages already present are not fetched again. Usage: scripts/setup.sh [--torch]
#   --torch  also install python3-torch and python3-canmatrix, needed only to regenerate test
#            fixtures and models.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
  libeigen3-dev libkissfft-dev catch2
  nlohmann-json3-dev libcli11-dev libzip-dev zipcmp zipmerge ziptool libssl-dev
  libbenchmark-dev
  # The CAN test bench: a real kernel CAN stack in User-Mode Linux, and independent tools on it.
  user-mode-linux kmod iproute2 can-utils python3-can
)
for arg in "$@"; do
  case "$arg" in
    --torch) packages+=(python3-torch python3-canmatrix) ;;
    *) echo "setup.sh: unknown option '$arg' (known: --torch)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup.sh: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup.sh: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

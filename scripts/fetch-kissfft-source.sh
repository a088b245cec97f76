#!/usr/bin/env bash
# Fetches Debian's KISS FFT source package, the very version of the installed libkissfft-dev,
# for FLIPNET_STATIC_FIRMWARE (docs/targets.md): Debian ships KISS FFT as a shared library only.
# A private deb-src list and package index are used, so the machine's apt sources stay as they
# are. The source is unpacked by dpkg-source (Debian's patches applied) into
# $FLIPNET_DEPS_DIR/kissfft, and replaced only when the installed version changes.
# Usage: FLIPNET_DEPS_DIR=/usr/local/src/flipnet-rt scripts/fetch-kissfft-source.sh
set -euo pipefail
deps=${FLIPNET_DEPS_DIR:-/usr/local/src/flipnet-rt}
target=$deps/kissfft
version=$(dpkg-query -W -f='${source:Version}\n' libkissfft-dev | head -n 1)
[ -n "$version" ] || { echo "fetch-kissfft-source.sh: libkissfft-dev is not installed" >&2; exit 1; }
if [ -f "$target/kiss_fftr.c" ] && [ "$(cat "$target/.debian-version" 2>/dev/null)" = "$version" ]; then
  echo "fetch-kissfft-source.sh: KISS FFT $version source present in $target"
  exit 0
fi
echo "fetch-kissfft-source.sh: fetching the kissfft $version source package into $target"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/sources" "$work/lists/partial" "$work/unpack"
printf '%s\n' 'Types: deb-src' 'URIs: http://deb.debian.org/debian' \
  'Suites: bookworm bookworm-updates' 'Components: main' \
  'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' > "$work/sources/debian-src.sources"
apt_options=(-o Dir::Etc::sourcelist=/dev/null -o "Dir::Etc::sourceparts=$work/sources"
             -o "Dir::State::Lists=$work/lists" -o APT::Sandbox::User=root)
apt-get "${apt_options[@]}" update -qq
(cd "$work/unpack" && apt-get "${apt_options[@]}" source -qq "kissfft=$version" >/dev/null)
unpacked=$(find "$work/unpack" -mindepth 1 -maxdepth 1 -type d -name 'kissfft-*' | head -n 1)
if [ -z "$unpacked" ] || [ ! -f "$unpacked/kiss_fftr.c" ]; then
  echo "fetch-kissfft-source.sh: the kissfft $version source package did not unpack" >&2
  exit 1
fi
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" mkdir -p "$deps"
"${sudo_cmd[@]}" rm -rf "$target.new"
"${sudo_cmd[@]}" cp -r "$unpacked" "$target.new"
echo "$version" | "${sudo_cmd[@]}" tee "$target.new/.debian-version" >/dev/null
"${sudo_cmd[@]}" rm -rf "$target"
"${sudo_cmd[@]}" mv "$target.new" "$target"
echo "fetch-kissfft-source.sh: KISS FFT $version source in $target"

#!/bin/sh
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages Lucerna needs to build and test, if any is missing.
# As root it runs apt-get; otherwise it prints the exact command to run.
set -eu
PACKAGES="build-essential cmake pkg-config libfyaml-dev zlib1g-dev libzstd-dev libembree-dev libpng-dev libopenexr-dev libassimp-dev libcairo2-dev valgrind"
# lucerna panel: libmicrohttpd; its browser tests: Debian's chromium, node and npm (playwright-core
# from tests/panel/package-lock.json, installed below with `npm ci`; no browser download).
PACKAGES="$PACKAGES libmicrohttpd-dev chromium"
# node and npm: any install will do (a NodeSource nodejs carries its own npm); else Debian's.
command -v node >/dev/null 2>&1 || PACKAGES="$PACKAGES nodejs"
command -v npm >/dev/null 2>&1 || PACKAGES="$PACKAGES npm"
# clang and its runtime (libFuzzer, sanitizers) build the fuzz targets of tests/fuzz/run.sh.
PACKAGES="$PACKAGES clang libclang-rt-14-dev"
# Python 3 and NumPy for python/ and its tests; man-db and groff for the man page test.
PACKAGES="$PACKAGES python3 python3-numpy man-db groff-base"
# `scripts/setup.sh --deb`: also what `make deb` and `make deb-check` need.
if [ "${1:-}" = "--deb" ]; then
  PACKAGES="$PACKAGES debhelper dh-python dpkg-dev lintian fakeroot"
fi
# Slurm and munge: the farm's end-to-end test (tests/farm/test_slurm.sh) runs a one-node Slurm.
PACKAGES="$PACKAGES slurm-wlm munge"
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
panel_npm() {
  if [ ! -d "$(dirname "$0")/../tests/panel/node_modules/playwright-core" ] && command -v npm >/dev/null 2>&1; then
    (cd "$(dirname "$0")/../tests/panel" && npm ci --no-audit --no-fund)
  fi
}
if [ -z "$missing" ]; then panel_npm; exit 0; fi
if [ "$(id -u)" = 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends $missing
elif command -v sudo >/dev/null 2>&1; then
  sudo apt-get update && sudo apt-get install -y --no-install-recommends $missing
else
  echo "lucerna setup: missing packages:$missing" >&2
  echo "run as root:  apt-get update && apt-get install -y$missing" >&2
  exit 1
fi
panel_npm

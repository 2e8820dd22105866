#!/bin/sh
# SPDX-License-Identifier: MIT
# `make deb-check`: builds the Debian packages from a scratch copy of the tree
# (dpkg-buildpackage -us -uc -b, its own tests included), runs lintian on them (failing on any
# error or warning not overridden in debian/*.lintian-overrides), checks what each package
# holds, that apt could install them (apt-get --simulate), and uses the unpacked packages: the
# program renders, a C program builds with pkg-config, and `python3 -c "import lucerna"`.
# The packages are left in $LC_DEB_OUT (default build/deb/). Needs debhelper, dh-python,
# lintian (scripts/setup.sh --deb installs them).
set -eu
cd "$(dirname "$0")/.."
src=$(pwd)
out=${LC_DEB_OUT:-$src/build/deb}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lucerna-deb.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
start=$(date +%s)
mkdir -p "$tmp/lucerna-0.1.0" "$out"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git ls-files -co --exclude-standard | grep -v '^build' | tar -cf - -T - | tar -xf - -C "$tmp/lucerna-0.1.0"
else
  tar --exclude='./build*' -cf - . | tar -xf - -C "$tmp/lucerna-0.1.0"
fi
cd "$tmp/lucerna-0.1.0"
DEB_BUILD_OPTIONS="parallel=2 ${DEB_BUILD_OPTIONS:-}" dpkg-buildpackage -us -uc -b > "$tmp/build.log" 2>&1 ||
  { tail -n 60 "$tmp/build.log"; echo "FAIL: dpkg-buildpackage (log above)"; exit 1; }
cd "$tmp"
built=$(( $(date +%s) - start ))
echo "ok: dpkg-buildpackage -us -uc -b in ${built} s"
fail=0
ls ./*.deb
lintian --fail-on error,warning --info --display-info ./lucerna_*_*.changes > "$tmp/lintian.log" 2>&1 || fail=1
cat "$tmp/lintian.log"
if [ $fail = 0 ]; then echo "ok: lintian"; else echo "FAIL: lintian"; fi

has() { # package, path pattern
  if dpkg-deb -c "$1"_*.deb | grep -q "$2"; then echo "ok: $1 has $2"; else echo "FAIL: $1 lacks $2"; fail=1; fi
}
has lucerna ' ./usr/bin/lucerna$'
has lucerna 'man1/lucerna-render.1.gz'
has lucerna 'man5/lucerna-scene.5.gz'
has lucerna 'bash-completion/completions/lucerna'
has liblucerna0 'liblucerna.so.0 -> liblucerna.so.0.1.0'
has liblucerna-dev 'include/lucerna/api.h'
has liblucerna-dev 'liblucerna.a'
has liblucerna-dev 'pkgconfig/lucerna.pc'
has liblucerna-dev 'cmake/Lucerna/LucernaConfig.cmake'
has python3-lucerna 'dist-packages/lucerna/__init__.py'

if apt-get install --simulate -q ./*.deb > "$tmp/apt.log" 2>&1; then
  echo "ok: apt-get install --simulate ./*.deb"
else
  cat "$tmp/apt.log"; echo "FAIL: apt could not install the packages"; fail=1
fi

root=$tmp/root
for d in ./*.deb; do dpkg-deb -x "$d" "$root"; done
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
export LD_LIBRARY_PATH="$root/usr/lib/$multiarch"
"$root/usr/bin/lucerna" render "$src/examples/receding-spheres.yaml" -o "$tmp/cli.png" \
  --set render.resolution_percentage=25 --progress none
PKG_CONFIG_PATH="$root/usr/lib/$multiarch/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$root" \
  sh -c "cc -o '$tmp/app' '$src/examples/api/render_scene.c' \$(pkg-config --cflags --libs lucerna)"
"$tmp/app" "$src/examples/receding-spheres.yaml" "$tmp/app.png" > /dev/null
if cmp -s "$tmp/app.png" "$tmp/cli.png"; then echo "ok: a pkg-config program on the packages renders the CLI's image"; else echo "FAIL: app.png differs"; fail=1; fi
if PYTHONPATH="$root/usr/lib/python3/dist-packages" /usr/bin/python3 -c "import lucerna; print('python3 -c \"import lucerna\":', lucerna.version())"; then
  echo "ok: import lucerna"
else
  echo "FAIL: import lucerna"; fail=1
fi
cp ./*.deb ./*.changes ./*.buildinfo "$out"/
echo "packages in $out; whole check $(( $(date +%s) - start )) s"
exit $fail

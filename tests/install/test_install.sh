#!/bin/sh
# SPDX-License-Identifier: MIT
# `make install` into a temporary DESTDIR, then use it as a program outside the project would:
#  - examples/api/render_scene.c built with only `pkg-config --cflags --libs lucerna`, and
#    statically with `pkg-config --static`; a CMake project with only find_package(Lucerna)
#    (Lucerna::lucerna and Lucerna::lucerna_static); each program's PNG must be the same bytes
#    as the installed `lucerna render` writes;
#  - every installed header compiles alone as C11 and as C++ (-Wall -Wextra -pedantic -Werror);
#  - `man -l` renders every installed page without a warning;
#  - the bash completion loads and completes;
#  - the Python tests against the installed module and library;
#  - uninstalling with the manifest removes every file.
# Usage: test_install.sh BUILD_DIR SOURCE_DIR PREFIX LIBDIR PYTHON
set -eu
build=$1 src=$2 prefix=$3 libdir=$4 python=$5
tmp=$(mktemp -d "${TMPDIR:-/tmp}/lucerna-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
dest=$tmp/dest
root=$dest$prefix
fail=0
check() { # message, then the command
  msg=$1; shift
  if "$@"; then echo "ok: $msg"; else echo "FAIL: $msg"; fail=1; fi
}

DESTDIR=$dest cmake --install "$build" > "$tmp/install.log"
cp "$build/install_manifest.txt" "$tmp/manifest"

for f in bin/lucerna "$libdir/liblucerna.so.0" "$libdir/liblucerna.so" "$libdir/liblucerna.a" \
         "$libdir/pkgconfig/lucerna.pc" "$libdir/cmake/Lucerna/LucernaConfig.cmake" \
         include/lucerna/lucerna.h include/lucerna/api.h share/man/man1/lucerna.1 \
         share/man/man1/lucerna-render.1 share/man/man5/lucerna-scene.5 \
         share/bash-completion/completions/lucerna; do
  check "installed $f" test -e "$root/$f"
done
check "liblucerna.so.0 is a link to the versioned file" test -L "$root/$libdir/liblucerna.so.0"

export LD_LIBRARY_PATH="$root/$libdir"
scene=$src/examples/receding-spheres.yaml
"$root/bin/lucerna" render "$scene" -o "$tmp/cli.png" --set render.resolution_percentage=25 --progress none

# pkg-config sees the DESTDIR tree as if it were installed (the .pc files name $prefix).
pc() { PKG_CONFIG_PATH="$root/$libdir/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$dest" pkg-config "$@"; }
cc=${CC:-cc}
# shellcheck disable=SC2046
$cc -std=c11 -Wall -Wextra -Werror -o "$tmp/app-pc" "$src/examples/api/render_scene.c" \
    $(pc --cflags --libs lucerna)
check "pkg-config program needs liblucerna.so.0" sh -c "readelf -d '$tmp/app-pc' | grep -q 'liblucerna.so.0'"
"$tmp/app-pc" "$scene" "$tmp/pc.png" > /dev/null
check "pkg-config program's image = the CLI's" cmp "$tmp/pc.png" "$tmp/cli.png"
static_libs=$(pc --static --libs lucerna | sed 's/-llucerna\b/-l:liblucerna.a/')
# shellcheck disable=SC2086
$cc -std=c11 -Wall -Wextra -Werror -o "$tmp/app-static" "$src/examples/api/render_scene.c" \
    $(pc --cflags lucerna) $static_libs
check "static program has no liblucerna.so" sh -c "! readelf -d '$tmp/app-static' | grep -q liblucerna"
"$tmp/app-static" "$scene" "$tmp/static.png" > /dev/null
check "static program's image = the CLI's" cmp "$tmp/static.png" "$tmp/cli.png"

cmake -S "$src/tests/install/cmake-project" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$root" \
      -DLC_EXAMPLE="$src/examples/api/render_scene.c" > "$tmp/consumer.log" 2>&1 ||
  { cat "$tmp/consumer.log"; exit 1; }
cmake --build "$tmp/consumer" > "$tmp/consumer-build.log" 2>&1 || { cat "$tmp/consumer-build.log"; exit 1; }
"$tmp/consumer/app_shared" "$scene" "$tmp/cmake.png" > /dev/null
check "find_package program's image = the CLI's" cmp "$tmp/cmake.png" "$tmp/cli.png"
check "find_package static program has no liblucerna.so" sh -c "! readelf -d '$tmp/consumer/app_static' | grep -q liblucerna"
"$tmp/consumer/app_static" "$scene" "$tmp/cmake-static.png" > /dev/null
check "find_package static program's image = the CLI's" cmp "$tmp/cmake-static.png" "$tmp/cli.png"

for h in "$root"/include/lucerna/*.h; do
  name=lucerna/$(basename "$h")
  printf '#include <%s>\n' "$name" > "$tmp/h.c"
  check "$name compiles as C11" $cc -std=c11 -Wall -Wextra -pedantic -Werror -fsyntax-only -I"$root/include" "$tmp/h.c"
  check "$name compiles as C++" ${CXX:-c++} -x c++ -std=c++11 -Wall -Wextra -pedantic -Werror -fsyntax-only -I"$root/include" "$tmp/h.c"
done

for p in "$root"/share/man/man*/*; do
  out=$(MANWIDTH=80 LC_ALL=C.UTF-8 man --warnings -E UTF-8 -l "$p" 2>&1 > /dev/null)
  check "man -l $(basename "$p") without warnings" test -z "$out"
  [ -z "$out" ] || echo "$out" | head -5
done

check "bash completion completes commands" bash -c ". '$root/share/bash-completion/completions/lucerna'
  COMP_WORDS=(lucerna re); COMP_CWORD=1; _lucerna; [ \"\${COMPREPLY[*]}\" = render ]"
check "bash completion completes --set keys" bash -c ". '$root/share/bash-completion/completions/lucerna'
  COMP_WORDS=(lucerna render '$scene' --set objects.Lamp.lamp.dist); COMP_CWORD=4; _lucerna
  [ \"\${COMPREPLY[*]}\" = objects.Lamp.lamp.distance= ]"

check "Python tests against the installed library" env -u LUCERNA_LIBRARY \
  PYTHONPATH="$root/lib/python3/dist-packages" LC_CLI="$root/bin/lucerna" LC_SOURCE_DIR="$src" \
  "$python" -m unittest discover -s "$src/python/tests" -q

DESTDIR=$dest sh "$src/scripts/uninstall.sh" "$tmp/manifest" > /dev/null
left=$(find "$root" -type f | head -5)
check "uninstall removed every installed file" test -z "$left"
[ -z "$left" ] || echo "$left"
exit $fail

#!/bin/sh
# SPDX-License-Identifier: MIT
# `make uninstall`: removes every file `make install` installed, as build/install_manifest.txt
# (written by cmake --install; it lists the paths without DESTDIR: pass the same DESTDIR)
# lists them, then the project's own folders left empty (include/lucerna, cmake/Lucerna, the Python
# package); shared folders such as share/man/man1 stay.
set -eu
manifest=${1:-build/install_manifest.txt}
[ -f "$manifest" ] || { echo "uninstall: no $manifest (run make install first)" >&2; exit 1; }
while IFS= read -r f || [ -n "$f" ]; do
  f=${DESTDIR:-}$f
  if [ -e "$f" ] || [ -L "$f" ]; then rm -f "$f" && echo "removed $f"; fi
  d=$(dirname "$f")
  case $(basename "$d") in lucerna|Lucerna) rm -rf "$d/__pycache__"; rmdir "$d" 2>/dev/null || true ;; esac
done < "$manifest"

#!/bin/sh
# SPDX-License-Identifier: MIT
# Puts the licence line `SPDX-License-Identifier: MIT` at the top of every source file the
# project tracks (C, C++, headers, CMake, Makefile, shell, Python, JavaScript), after a #!
# line if there is one. `scripts/spdx.sh --check` only lists the files without it and exits 1
# if there are any (the `license` test runs that).
set -eu
cd "$(dirname "$0")/.."
check=0
[ "${1:-}" = "--check" ] && check=1
missing=0
list_files() {
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files -co --exclude-standard
  else # an unpacked tarball: every file but the build folders
    find . -path ./build -prune -o -path './build-*' -prune -o -path ./obj-* -prune \
      -o -path ./.git -prune -o -type f -print | sed 's|^\./||'
  fi
}
list_files | while IFS= read -r f; do
  [ -f "$f" ] || continue
  case "$f" in
    debian/*) continue ;;
    *.c|*.h|*.cpp|*.hpp|*.h.in) style=c ;;
    *.js|*.mjs) style=js ;;
    *.cmake|*.cmake.in|*CMakeLists.txt|Makefile|*/Makefile|*.sh|*.py|.ci/run|*.pc.in|*.bash) style=hash ;;
    *) continue ;;
  esac
  head -n 3 "$f" | grep -q 'SPDX-License-Identifier: MIT' && continue
  if [ $check = 1 ]; then
    echo "$f: no 'SPDX-License-Identifier: MIT' in its first 3 lines (run scripts/spdx.sh)"
    echo x >> "${TMPDIR:-/tmp}/lc-spdx-missing.$$"
    continue
  fi
  case $style in
    c) line='/* SPDX-License-Identifier: MIT */' ;;
    js) line='// SPDX-License-Identifier: MIT' ;;
    hash) line='# SPDX-License-Identifier: MIT' ;;
  esac
  tmp="$f.spdx.$$"
  if head -n 1 "$f" | grep -q '^#!'; then
    { head -n 1 "$f"; echo "$line"; tail -n +2 "$f"; } > "$tmp"
  else
    { echo "$line"; cat "$f"; } > "$tmp"
  fi
  chmod --reference="$f" "$tmp"
  mv "$tmp" "$f"
  echo "added: $f"
done
if [ -f "${TMPDIR:-/tmp}/lc-spdx-missing.$$" ]; then
  rm -f "${TMPDIR:-/tmp}/lc-spdx-missing.$$"
  exit 1
fi

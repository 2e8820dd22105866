#!/bin/sh
# SPDX-License-Identifier: MIT
# The shared library exports exactly the committed list (tests/abi/lucerna.symbols), only lc_*
# names, and has the SONAME liblucerna.so.0. After a deliberate API change run
# scripts/update-symbols.sh and commit the list.
set -eu
lib=$1
list=$2
fail=0
actual=$(mktemp)
trap 'rm -f "$actual"' EXIT
nm -D --defined-only "$lib" | awk '{print $NF}' | LC_ALL=C sort > "$actual"
bad=$(grep -v '^lc_' "$actual" || true)
if [ -n "$bad" ]; then
  echo "FAIL: exported symbols without the lc_ prefix:"; echo "$bad"; fail=1
fi
if ! diff -u "$list" "$actual"; then
  echo "FAIL: the exported symbols differ from $list (- committed, + built)."
  echo "      If the change is deliberate: scripts/update-symbols.sh && git add tests/abi/lucerna.symbols"
  fail=1
fi
soname=$(readelf -d "$lib" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
if [ "$soname" != "liblucerna.so.0" ]; then
  echo "FAIL: SONAME is '$soname', expected liblucerna.so.0"; fail=1
fi
[ $fail = 0 ] && echo "ok: $(wc -l < "$actual") exported symbols, SONAME $soname"
exit $fail

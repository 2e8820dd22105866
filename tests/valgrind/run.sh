#!/bin/sh
# SPDX-License-Identifier: MIT
# Usage: run.sh LUCERNA SCENE OUTDIR
# Renders SCENE at 25 % (and a 5 % EXR) under valgrind memcheck: any invalid access, use of
# uninitialised memory or definite/possible leak fails the test (--error-exitcode=1). Exits 77
# (CTest's skip) only when valgrind is not installed.
set -u
cli=$1 scene=$2 out=$3
if ! command -v valgrind >/dev/null 2>&1; then
  echo "SKIP: valgrind is not installed (apt-get install valgrind); the memcheck render did not run"
  exit 77
fi
if [ ! -x "$cli" ]; then
  echo "FAIL: $cli is missing (built by the lucerna_valgrind_build target)"
  exit 1
fi
mkdir -p "$out"
# Embree picks its ISA at run time; valgrind hides AVX-512 in CPUID, and max_isa keeps Embree
# on AVX2 even so (docs/cli.md § Environment).
LC_EMBREE_CONFIG=max_isa=avx2
export LC_EMBREE_CONFIG
supp="$(dirname "$0")/lucerna.supp"
status=0
run() {
  name=$1
  shift
  echo "valgrind lucerna $*"
  if valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,possible \
      --track-origins=yes --suppressions="$supp" -q "$cli" "$@"; then
    echo "ok: $name"
  else
    echo "FAIL: $name (valgrind or lucerna exited $?)"
    status=1
  fi
}
rm -f "$out/small.png" "$out/tiny.exr"
run "render 160x90 PNG, 2 threads" render "$scene" -o "$out/small.png" --threads 2 \
  --set render.resolution_percentage=25
run "render 32x18 EXR, 1 thread" render "$scene" -o "$out/tiny.exr" --threads 1 \
  --set render.resolution_percentage=5
run "info" info "$scene"
for f in "$out/small.png" "$out/tiny.exr"; do
  if [ ! -s "$f" ]; then
    echo "FAIL: $f was not written"
    status=1
  fi
done
if [ $status -eq 0 ]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; fi
exit $status

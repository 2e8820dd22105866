#!/bin/sh
# SPDX-License-Identifier: MIT
# Renders each .blend that has a BI 2.79 reference in SHARED/public-bi279/ at 25 % (as the
# references were made) to EXR and compares: the numbers of docs/blend.md. Needs the shared
# data folder (not part of a clone): tests/blend/bi_compare.sh ../shared/data/blend
set -u
shared=${1:?usage: bi_compare.sh SHARED_BLEND_FOLDER}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${TMPDIR:-/tmp}/lucerna-bi-compare
mkdir -p "$out"
for ref in "$shared"/public-bi279/*.exr; do
  name=$(basename "$ref" .exr)
  blend="$shared/public/$name.blend"
  [ -f "$blend" ] || blend="$shared/$name.blend"
  res=$("$root/build/lucerna" render "$blend" --set render.resolution_percentage=25 \
        --threads 2 --progress none -o "$out/$name.exr" 2>&1 >/dev/null) ||
    { echo "$name: not rendered: $(echo "$res" | head -1 | sed 's/.*error: //')"; continue; }
  echo "$name: $("$root/build/tests/bi_compare" "$out/$name.exr" "$ref")"
done

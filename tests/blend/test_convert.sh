#!/bin/sh
# SPDX-License-Identifier: MIT
# For every .blend fixture: rendering the file and rendering `lucerna convert`'s YAML of it
# give the same EXR, byte for byte (docs/blend.md). Small frames (10 %) keep it quick.
set -eu
cli=${LC_CLI:?}
src=${LC_SOURCE_DIR:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
for f in "$src"/tests/blend/data/*.blend; do
  name=$(basename "$f" .blend)
  if ! "$cli" convert "$f" -o "$tmp/$name.yaml" 2>"$tmp/err"; then
    # Documented (docs/blend.md): area lamps wait for the lamp types of the scene format.
    if [ "$name" = AreaLight_269 ] && grep -q 'shadow_ray_samples_x: unknown key' "$tmp/err"; then
      continue
    fi
    cat "$tmp/err" >&2
    exit 1
  fi
  "$cli" render "$f" --set render.resolution_percentage=10 --threads 2 --progress none -o "$tmp/a.exr"
  "$cli" render "$tmp/$name.yaml" --set render.resolution_percentage=10 --threads 2 --progress none -o "$tmp/b.exr"
  if ! cmp -s "$tmp/a.exr" "$tmp/b.exr"; then
    echo "FAIL: $name: the .blend and its converted YAML render differently" >&2
    exit 1
  fi
  n=$((n + 1))
done
echo "$n files: .blend and converted YAML renders identical"

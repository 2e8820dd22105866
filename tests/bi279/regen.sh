#!/bin/sh
# SPDX-License-Identifier: MIT
# Regenerates every reference render of tests/bi279 with the real Blender 2.79 (BI):
# for each case folder cases/NAME it runs NAME/scene.py (through export.py) in Blender on the case's base .blend
# (base.blend, or the file named in NAME/base.txt, relative to tests/bi279), then
# export.py, which writes NAME/scene.yaml, and renders NAME/bi279.exr (32-bit float RGBA).
#
#   tests/bi279/regen.sh [NAME...]        # all cases (and primitives/*.txt), or the named cases
#
# BI279 is the folder of the oracle (default: ../shared/tools/bi279 beside the checkout).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bi=${BI279:-$root/../shared/tools/bi279}
[ -x "$bi/render.sh" ] || { echo "regen.sh: no oracle at $bi (set BI279)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# base.blend: the 2.67 default-cube scene, built with bpy by make_base.py (when missing or older)
if [ ! -f "$here/base.blend" ] || [ "$here/make_base.py" -nt "$here/base.blend" ]; then
    "$bi/bin/blender" -b --factory-startup -noaudio --python "$here/make_base.py" -- \
        "$here/base.blend" > "$tmp/base.log" 2>&1 && [ -f "$here/base.blend" ] ||
        { cat "$tmp/base.log" >&2; echo "regen.sh: make_base.py failed" >&2; exit 1; }
fi
if [ $# -eq 0 ]; then
    set -- $(cd "$here/cases" && ls -d */ | tr -d /)
    # primitives/NAME.txt: the meshes of Blender's primitive operators (primitives.py)
    BI279_THREADS=1 "$bi/render.sh" "$here/base.blend" "$tmp/prim" --bi-opt resx=4 \
        --bi-opt resy=4 --py "$here/primitives.py" > "$tmp/prim.log" 2>&1 &&
        [ -f "$here/primitives/uv-sphere.txt" ] || { cat "$tmp/prim.log" >&2; exit 1; }
    echo "primitives: $(ls "$here/primitives" | wc -l) meshes"
fi
for name in "$@"; do
    dir=$here/cases/$name
    [ -f "$dir/scene.py" ] || { echo "regen.sh: $dir/scene.py missing" >&2; exit 2; }
    base=$here/base.blend
    [ -f "$dir/base.txt" ] && base=$here/$(cat "$dir/base.txt")
    rm -f "$dir/scene.yaml"
    BI279_CASE_DIR=$dir BI279_THREADS=1 \
        "$bi/render.sh" "$base" "$tmp/$name" --exr --bi-opt exr_codec=ZIP --py "$here/export.py" \
        > "$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log" >&2; echo "regen.sh: $name failed" >&2; exit 1; }
    grep -q "^Read blend: " "$tmp/$name.log" && [ -f "$dir/scene.yaml" ] &&
        [ -f "$tmp/${name}0001.exr" ] || { cat "$tmp/$name.log" >&2; echo "regen.sh: $name failed" >&2; exit 1; }
    mv "$tmp/${name}0001.exr" "$dir/bi279.exr"
    echo "$name: $(grep -o 'Sce:.*' "$tmp/$name.log" | tail -1)"
done

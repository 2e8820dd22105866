#!/bin/sh
# SPDX-License-Identifier: MIT
# lucerna render --frames/--frame/--tile, lucerna merge and animated scenes, end to end.
# Expected names come from Blender 2.79's RenderSettings.frame_path (see tests/anim/README.md);
# expected images are independent renders of the same values (a --set render, a whole frame).
# Ends with "N passed, N failed" and exits nonzero on any failure.
set -u
CLI=${LC_CLI:?LC_CLI must name the lucerna binary}
case $CLI in /*) ;; *) CLI=$(pwd)/$CLI ;; esac
PASS=0
FAIL=0
T=$(mktemp -d "${TMPDIR:-/tmp}/lc_frames.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT HUP INT TERM
cd "$T" || exit 1
ok() { PASS=$((PASS + 1)); }
bad() { FAIL=$((FAIL + 1)); echo "FAIL: $*" >&2; }
check() { desc=$1; shift; if "$@"; then ok; else bad "$desc"; fi; }

# A small still scene (no animation) and an animated copy of it.
cat >still.yaml <<'YAML'
format: lucerna/1
render: {resolution_x: 48, resolution_y: 30, use_antialiasing: false}
camera: {location: [6, -6, 4], look_at: [0, 0, 0.5]}
materials: [{name: m, diffuse_color: [0.8, 0.5, 0.3]}]
objects:
  - {name: Floor, type: MESH, material: m, mesh: {primitive: PLANE, radius: 5}}
  - {name: Ball, type: MESH, material: m, use_smooth: true, location: [0, 0, 1], mesh: {primitive: UV_SPHERE}}
  - {name: Lamp, type: LAMP, location: [2, -3, 4], lamp: {energy: 1, distance: 10, shadow_method: RAY_SHADOW}}
YAML
cp still.yaml anim.yaml
cat >>anim.yaml <<'YAML'
  # (the frame keys and the animation)
YAML
sed -i 's/use_antialiasing: false}/use_antialiasing: false, frame_start: 1, frame_end: 5, frame_current: 2}/' anim.yaml
cat >>anim.yaml <<'YAML'
animation:
  - id_root: LAMP
    id: Lamp
    fcurves:
      - data_path: energy
        extrapolation: LINEAR
        keyframes:
          - {co: [1, 1], interpolation: LINEAR}
          - {co: [5, 3], interpolation: LINEAR}
  - id_root: OBJECT
    id: Lamp
    fcurves:
      - {data_path: location, index: 0, keyframes: [{co: [1, 2], interpolation: LINEAR}, {co: [5, -2]}]}
      - {data_path: hide_render, keyframes: [{co: [1, 0]}]}
YAML

# 1. A plain still keeps its exact name.
"$CLI" render still.yaml -o plain.png 2>err
check "still: rc 0, one file named as -o" test -f plain.png
check "still: nothing else written" test "$(ls | grep -c '^plain')" = 1

# 2. Blender's naming (frame_path of Blender 2.79: out -> out0001, fr-#### -> fr-0012,
#    a##b### -> a##b012 (the last run), x# -> x12345 (at least N digits), -3 -> -003).
"$CLI" render still.yaml --frames 1-3 -o n/out.png --progress lines 2>err
check "naming: out.png -> out0001..0003.png" test -f n/out0001.png -a -f n/out0002.png -a -f n/out0003.png
check "progress: one line per frame" test "$(grep -c 'lucerna render: frame [123] ([123]/3)' err)" = 3
check "summary line" grep -q '3 frames: 3 rendered, 0 skipped, 0 failed' err
"$CLI" render still.yaml --frame 12 -o 'n/fr-####.png' 2>err && check "fr-#### frame 12" test -f n/fr-0012.png
"$CLI" render still.yaml --frame 12 -o 'n/a##b###.png' 2>err && check "a##b### frame 12" test -f 'n/a##b012.png'
"$CLI" render still.yaml --frame 12345 -o 'n/x#.png' 2>err && check "x# frame 12345" test -f n/x12345.png
"$CLI" render still.yaml --frames 2-8:3 -o 'n/s##.png' 2>err
check "step 3: frames 2, 5, 8" test -f n/s02.png -a -f n/s05.png -a -f n/s08.png -a ! -f n/s03.png
mkdir -p 'd##'
"$CLI" render still.yaml --frame 7 -o 'd##/y.png' 2>err && check "# in a folder is not a frame" test -f 'd##/y0007.png'
# Blender draws every still frame the same: the frames equal the plain still bit for bit.
check "frames of a still scene equal the still" cmp -s plain.png n/out0002.png

# 3. Bad values: exit 2.
"$CLI" render still.yaml --frames 5-2 -o x.png 2>err; check "--frames 5-2: exit 2" test $? = 2
"$CLI" render still.yaml --tile 9/8 -o x.png 2>err; check "--tile 9/8: exit 2" test $? = 2

# 4. Restartable: --no-overwrite skips existing frames; --placeholders creates them first.
rm -rf r && mkdir r && "$CLI" render still.yaml --frames 1-2 -o r/f.png 2>/dev/null
before=$(stat -c %Y.%s r/f0001.png)
: >r/f0003.png.partial
"$CLI" render still.yaml --frames 1-4 -o r/f.png --no-overwrite --progress lines 2>err
check "--no-overwrite: 2 skipped, 2 rendered" grep -q '4 frames: 2 rendered, 2 skipped' err
check "--no-overwrite: the existing file is kept" test "$(stat -c %Y.%s r/f0001.png)" = "$before"
: >r/f0005.png
"$CLI" render still.yaml --frames 5-5 -o r/f.png --no-overwrite 2>err
check "--no-overwrite without --placeholders renders over an empty (killed) placeholder" test -s r/f0005.png
: >r/f0006.png
"$CLI" render still.yaml --frames 6-6 -o r/f.png --no-overwrite --placeholders 2>err
check "--placeholders --no-overwrite: an empty file is another machine's frame" test ! -s r/f0006.png
"$CLI" render still.yaml --frames 7-7 -o r/f.png --placeholders 2>err
check "--placeholders: the frame is written over its placeholder" cmp -s r/f0007.png plain.png
check "no temporary files left" test -z "$(ls -A r | grep '^\.')"

# 5. Animation: frame 3 of energy 1 -> 3 over frames 1..5 (LINEAR) is energy 2, and the lamp's
#    x goes 2 -> -2 (Bezier with both handles on the keys: x = 2 - 4(3t^2 - 2t^3), t from
#    frame = 1 + 4(3t^2 - 2t^3) → at frame 3, 3t^2 - 2t^3 = 1/2, x = 0 exactly).
"$CLI" render anim.yaml --frames 3-3 -o a/a.exr 2>err
check "unsupported channel: one warning naming it" test "$(grep -c 'warning: animation\[1\].fcurves\[1\]: OBJECT "Lamp" hide_render\[0\]' err)" = 1
"$CLI" render still.yaml -o a/ref3.exr --set objects.Lamp.lamp.energy=2 --set 'objects.Lamp.location=[0, -3, 4]' 2>err
check "frame 3 equals a render of its values" cmp -s a/a0003.exr a/ref3.exr
# No option: the scene's own range 1..5.
"$CLI" render anim.yaml -o a/r.png 2>err
check "the scene's range: frames 1..5" test -f a/r0001.png -a -f a/r0005.png -a ! -f a/r0006.png -a ! -f a/r.png
# Linear extrapolation past the last key: energy 3 + 0.5·(7-5) = 4.
"$CLI" render anim.yaml --frame 7 -o a/e.exr 2>err
"$CLI" render still.yaml -o a/ref7.exr --set objects.Lamp.lamp.energy=4 --set 'objects.Lamp.location=[-2, -3, 4]' 2>err
check "extrapolated frame 7 equals a render of its values" cmp -s a/e0007.exr a/ref7.exr
# A channel leaving its range is an error naming the channel and the frame.
"$CLI" render anim.yaml --frame -2 -o a/neg.exr 2>err; rc=$?
check "energy < 0 at frame -2: exit 2" test $rc = 2
check "the error names the channel and frame" grep -q 'LAMP "Lamp" energy\[0\]: expected a value >= 0; got -0.5 at frame -2' err
# falloff --frame uses the animated lamp: at frame 3 the energy is 2.
"$CLI" falloff anim.yaml --lamp Lamp --frame 3 --at 0 >fo.txt 2>err
"$CLI" falloff still.yaml --lamp Lamp --set objects.Lamp.lamp.energy=2 --at 0 >fs.txt 2>err
check "falloff --frame 3 = falloff of energy 2" cmp -s fo.txt fs.txt

# 6. Tiles: the merge of every tile count is the whole render, bit for bit.
for ext in exr pfm png; do
    "$CLI" render still.yaml -o whole.$ext 2>/dev/null
    for n in 1 2 3 4 5 6 7 8 12; do
        rm -rf tl && mkdir tl
        i=1
        while [ $i -le $n ]; do "$CLI" render still.yaml --tile $i/$n -o tl/t$i.$ext 2>/dev/null; i=$((i + 1)); done
        "$CLI" merge tl/t*.$ext -o merged.$ext 2>err
        # (the scene is compat 2.49: no colour management, so a PNG has no sRGB chunk either)
        check "$ext: $n tiles merge to the whole frame" cmp -s merged.$ext whole.$ext
    done
done
rm -rf tl && mkdir tl
for i in 1 2 3 4; do "$CLI" render still.yaml --tile $i/4 -o tl/t$i.exr 2>/dev/null; done
"$CLI" merge tl/t1.exr tl/t2.exr tl/t3.exr -o m.exr 2>err; check "a missing tile: exit 2" test $? = 2
check "names the missing tile" grep -q 'tile 4/4 is missing' err
"$CLI" merge tl/t1.exr tl/t2.exr tl/t3.exr tl/t3.exr -o m.exr 2>err; check "a doubled tile: exit 2" test $? = 2
"$CLI" render still.yaml --tile 4/4 -o tl/o4.exr --set render.seed=3 2>/dev/null
"$CLI" merge tl/t1.exr tl/t2.exr tl/t3.exr tl/o4.exr -o m.exr 2>err; check "a tile of another render: exit 2" test $? = 2
check "no merged file after a refusal" test ! -f m.exr

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]

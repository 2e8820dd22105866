#!/bin/sh
# SPDX-License-Identifier: MIT
# End-to-end tests of the lucerna command line (scene-format.md §2, §8). LC_CLI is the
# binary. Every expected value is worked out by hand in the comments. Ends with the line
# "N passed, N failed" and exits nonzero on any failure.
set -u

CLI=${LC_CLI:?LC_CLI must name the lucerna binary}
case $CLI in /*) ;; *) CLI=$(pwd)/$CLI ;; esac # the tests run in a temporary folder
PASS=0
FAIL=0
T=$(mktemp -d "${TMPDIR:-/tmp}/lc_cli.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT HUP INT TERM
TAB=$(printf '\t')

ok() { PASS=$((PASS + 1)); }
bad() { FAIL=$((FAIL + 1)); echo "FAIL: $*" >&2; }
check() { # check DESCRIPTION COMMAND...: passes when the command succeeds
    desc=$1
    shift
    if "$@"; then ok; else bad "$desc"; fi
}

# run ARGS...: runs the CLI in the current folder; sets RC, and leaves $T/out and $T/err.
run() {
    "$CLI" "$@" >"$T/out" 2>"$T/err"
    RC=$?
}
expect_rc() { # expect_rc N DESCRIPTION
    if [ "$RC" -eq "$1" ]; then ok; else bad "$2: exit $RC, expected $1 (stderr: $(head -c 300 "$T/err"))"; fi
}
out_has() { if grep -q -e "$1" "$T/out"; then ok; else bad "$2: stdout lacks '$1'"; fi; }
err_has() { if grep -q -e "$1" "$T/err"; then ok; else bad "$2: stderr lacks '$1'"; fi; }
out_is() { # out_is FILE_WITH_EXPECTED DESCRIPTION
    if cmp -s "$1" "$T/out"; then ok; else bad "$2: stdout differs:"; diff "$1" "$T/out" >&2; fi
}
empty_dir() { [ -z "$(ls -A "$1")" ]; }

# The 32-bit big-endian integer at byte offset $2 of file $1 (a PNG's IHDR width is at 16,
# height at 20).
be32() {
    od -An -tu1 -j "$2" -N4 "$1" | awk '{ print ((($1 * 256 + $2) * 256 + $3) * 256 + $4) }'
}

# A JSON number member of a one-line object in $T/out.
json_num() {
    sed -n "s/.*\"$1\": *\([0-9][0-9.eE+-]*\).*/\1/p" "$T/out"
}

mkdir -p "$T/scenes" "$T/work"
# 48 × 36, an ortho camera straight down onto a plane that fills the view, one lamp.
cat >"$T/scenes/plane.yaml" <<'EOF'
format: lucerna/1
render: {resolution_x: 48, resolution_y: 36, use_antialiasing: false}
world: {horizon_color: [0, 0, 0]}
camera: {type: ORTHO, ortho_scale: 6, location: [0, 0, 5], rotation_euler: [0, 0, 0]}
objects:
  - {name: Floor, type: MESH, mesh: {primitive: PLANE, radius: 10}}
  - {name: Lamp, type: LAMP, location: [0.5, 0.2, 2]}
EOF
# One of each primitive with a known BI triangle count (a quad counts 2):
# UV sphere 32 × 16: 32·14 quads + 2·32 pole triangles = 448·2 + 64 = 960; cube 6 quads = 12;
# plane 2; ico sphere subdivisions 2 = 80; grid 10 × 10 vertices = 81 quads = 162.
cat >"$T/scenes/prims.yaml" <<'EOF'
format: lucerna/1
objects:
  - {name: Ball, type: MESH, mesh: {primitive: UV_SPHERE}}
  - {name: Box, type: MESH, mesh: {primitive: CUBE}}
  - {name: Sheet, type: MESH, mesh: {primitive: PLANE}}
  - {name: Ico, type: MESH, mesh: {primitive: ICO_SPHERE}}
  - {name: Mesh, type: MESH, mesh: {primitive: GRID}}
  - {name: Lamp, type: LAMP, location: [0, 0, 5]}
EOF
# An invalid scene: the error is at line 5, column 51 (the value "INVSQUARE").
cat >"$T/scenes/broken.yaml" <<'EOF'
format: lucerna/1
render: {resolution_x: 8, resolution_y: 8}
objects:
  - {name: Floor, type: MESH, mesh: {primitive: PLANE}}
  - {name: Lamp, type: LAMP, lamp: {falloff_type: INVSQUARE}}
EOF
PLANE=$T/scenes/plane.yaml
cd "$T/work" || exit 1

# ---- --version, --help, COMMAND --help, bad commands ----
run --version
expect_rc 0 "--version"
if grep -Eq '^lucerna [0-9]+\.[0-9]+\.[0-9]+$' "$T/out" && [ "$(wc -l <"$T/out")" -eq 1 ]; then ok; else bad "--version prints 'lucerna X.Y.Z': $(cat "$T/out")"; fi
run --help
expect_rc 0 "--help"
for w in render info falloff --version; do out_has "$w" "--help"; done
run render --help
expect_rc 0 "render --help"
for w in "-o OUT" "--depth" "--set KEY=VALUE" "--threads" "--region X0 Y0 X1 Y1" "--progress" "--stats" "--shadow-culling"; do
    out_has "$w" "render --help"
done
run falloff --help
expect_rc 0 "falloff --help"
for w in "--at" "--from" "--steps" "--compat" "--lamp"; do out_has "$w" "falloff --help"; done
run info --help
expect_rc 0 "info --help"
run
expect_rc 2 "no command"
run frobnicate
expect_rc 2 "unknown command"
err_has "frobnicate" "unknown command"
run render
expect_rc 2 "render without a scene"
run render "$PLANE" --no-such-option
expect_rc 2 "render with an unknown option"
check "a bad command line writes nothing" empty_dir "$T/work"

# ---- falloff ----
# 2.49 default lamp: INVERSE_LINEAR, D = 20, energy 1: D/(D + r) in float:
# 20/30 = 0.666666686534… → %.9g 0.666666687; 20/40 = 0.5; 20/60 = 0.333333343267… → 0.333333343.
run falloff --at 0,10,20,40
expect_rc 0 "falloff --at"
printf 'distance\tvisibility\tintensity\n0\t1\t1\n10\t0.666666687\t0.666666687\n20\t0.5\t0.5\n40\t0.333333343\t0.333333343\n' >"$T/want"
out_is "$T/want" "falloff --at 0,10,20,40"
# --steps 5 from 0 to 40: 0, 10, 20, 30, 40; 20/50 = 0.4 → float 0.400000006.
run falloff --from 0 --to 40 --steps 5
expect_rc 0 "falloff --from --to --steps"
printf 'distance\tvisibility\tintensity\n0\t1\t1\n10\t0.666666687\t0.666666687\n20\t0.5\t0.5\n30\t0.400000006\t0.400000006\n40\t0.333333343\t0.333333343\n' >"$T/want"
out_is "$T/want" "falloff --from 0 --to 40 --steps 5"
# 2.79 default lamp: INVERSE_SQUARE, D = 25: 25/(25 + 25) = 0.5; 25/(25 + 100) = 0.2 → 0.200000003.
run falloff --compat 2.79 --at 0,5,10
expect_rc 0 "falloff --compat 2.79"
printf 'distance\tvisibility\tintensity\n0\t1\t1\n5\t0.5\t0.5\n10\t0.200000003\t0.200000003\n' >"$T/want"
out_is "$T/want" "falloff --compat 2.79 --at 0,5,10"
# Negative, energy 2: intensity = −2 × 0.666666687 = −1.33333337 (2 × the float is exact).
run falloff --set energy=2 --set use_negative=true --at 10
expect_rc 0 "falloff negative"
printf 'distance\tvisibility\tintensity\n10\t0.666666687\t-1.33333337\n' >"$T/want"
out_is "$T/want" "falloff --set energy=2 --set use_negative=true --at 10"
# CONSTANT with the Sphere, D = 10: (D − r)/D = 0.5 at 5, 0 at 10 and beyond.
run falloff --set falloff_type=CONSTANT --set use_sphere=true --set distance=10 --at 5,10,12
expect_rc 0 "falloff sphere"
printf 'distance\tvisibility\tintensity\n5\t0.5\t0.5\n10\t0\t0\n12\t0\t0\n' >"$T/want"
out_is "$T/want" "falloff CONSTANT + sphere"
# A scene lamp: plane.yaml's Lamp is a 2.49 default lamp.
run falloff "$PLANE" --lamp Lamp --at 20
expect_rc 0 "falloff SCENE --lamp"
printf 'distance\tvisibility\tintensity\n20\t0.5\t0.5\n' >"$T/want"
out_is "$T/want" "falloff SCENE --lamp Lamp --at 20"
run falloff "$PLANE" --lamp Nope --at 1
expect_rc 2 "falloff with an unknown lamp"
# Bad --set values: exit 2, cited as --set:N.
run falloff --set distance=abc --at 1
expect_rc 2 "falloff bad --set"
err_has "^--set:1:" "falloff bad --set"
err_has "error: distance" "falloff bad --set"
run falloff --set distance=5 --set falloff_type=INVSQUARE --at 1
expect_rc 2 "falloff second bad --set"
err_has "^--set:2:" "falloff second bad --set"
run falloff --at 1,x
expect_rc 2 "falloff bad --at"
run falloff --from 0 --to 4 --steps 1
expect_rc 2 "falloff --steps 1"
run falloff --from 0 --to 4
expect_rc 2 "falloff without --steps"

# ---- render: default output, formats, errors ----
cp "$PLANE" "$T/scenes/my.scene.yaml"
run render ../scenes/my.scene.yaml
expect_rc 0 "render with the default output"
# The default is <stem>.png in the current folder: "my.scene.png", here, not beside the scene.
if [ -f my.scene.png ] && [ ! -e ../scenes/my.scene.png ]; then ok; else bad "render default output is ./my.scene.png: $(ls -A)"; fi
if [ "$(od -An -c -N4 my.scene.png | tr -d ' ')" = "211PNG" ]; then ok; else bad "default output is a PNG"; fi
check "default PNG width" [ "$(be32 my.scene.png 16)" -eq 48 ]
check "default PNG height" [ "$(be32 my.scene.png 20)" -eq 36 ]
# IHDR bit depth (byte 24) 8 and colour type (byte 25) 2 = RGB; --depth 16 gives 16.
check "8-bit RGB" [ "$(od -An -tu1 -j24 -N2 my.scene.png | tr -s ' ')" = " 8 2" ]
run render "$PLANE" -o deep.png --depth 16
expect_rc 0 "render --depth 16"
check "16-bit RGB" [ "$(od -An -tu1 -j24 -N2 deep.png | tr -s ' ')" = " 16 2" ]
run render "$PLANE" -o img.pfm
expect_rc 0 "render -o .pfm"
# "PF\n48 36\n-1.0\n" then 48·36·3 floats.
check "PFM header" [ "$(head -c 14 img.pfm | od -An -c | tr -d ' \n')" = 'PF\n4836\n-1.0\n' ]
check "PFM size" [ "$(wc -c <img.pfm)" -eq $((14 + 48 * 36 * 12)) ]
run render "$PLANE" -o img.exr
expect_rc 0 "render -o .exr"
# OpenEXR magic 76 2f 31 01 = 118 47 49 1.
check "EXR magic" [ "$(od -An -tu1 -N4 img.exr | tr -s ' ')" = " 118 47 49 1" ]
run render "$PLANE" -o img.jpg
expect_rc 2 "render -o .jpg"
check "no .jpg" [ ! -e img.jpg ]
# Threads do not change the image.
run render "$PLANE" --set render.use_antialiasing=true --threads 1 -o t1.png
expect_rc 0 "render --threads 1"
run render "$PLANE" --set render.use_antialiasing=true --threads 2 -o t2.png
expect_rc 0 "render --threads 2"
check "--threads 1 and 2 give the same file" cmp -s t1.png t2.png
# Thread bounds: --threads takes 0 (all cores) to 1024; render.threads any count >= 0, at
# most 1024 (and never more than there are tiles) being used.
for bad in -1 1025 abc 2.5; do
    run render "$PLANE" --threads "$bad" -o tb.png
    expect_rc 2 "render --threads $bad"
    err_has "threads" "render --threads $bad"
done
check "a bad --threads writes no file" [ ! -e tb.png ]
run render "$PLANE" --set render.use_antialiasing=true --threads 0 -o t0.png
expect_rc 0 "render --threads 0 (all cores)"
check "--threads 0 gives the same file" cmp -s t1.png t0.png
run render "$PLANE" --set render.threads=-1 -o tb.png
expect_rc 2 "render.threads=-1"
err_has "^--set:1:" "render.threads=-1"
run render "$PLANE" --set render.threads=100000 --stats - -o tb.png
expect_rc 0 "render.threads=100000"
check "render.threads=100000 uses at most 1024 threads" \
    [ "$(sed -n 's/.*"threads": \([0-9]*\).*/\1/p' "$T/out")" -le 1024 ]
rm -f t0.png tb.png
rm -f ./*.png ./*.pfm ./*.exr

# A scene error: exit 2, a file:line:column diagnostic, and no file (nor a temporary one).
run render ../scenes/broken.yaml
expect_rc 2 "render of an invalid scene"
err_has "broken.yaml:5:51: error: objects\[1\].lamp.falloff_type: expected one of" "scene error format"
err_has 'got "INVSQUARE"' "scene error format"
run render ../scenes/broken.yaml -o named.png
expect_rc 2 "render of an invalid scene with -o"
check "an invalid scene writes no file" empty_dir "$T/work"
check "an invalid scene writes nothing beside the scene" [ ! -e ../scenes/broken.png ]
run render ../scenes/missing.yaml -o x.png
expect_rc 2 "render of a missing scene"
# A bad --set in render: exit 2, --set:N, no file.
run render "$PLANE" --set render.resolution_x=12 --set render.resolution_x=abc -o x.png
expect_rc 2 "render with a bad --set"
err_has "^--set:2:" "render with a bad --set"
run render "$PLANE" --set objects.NoSuch.location=[0,0,0] -o x.png
expect_rc 2 "render --set of a missing list item"
err_has "^--set:1:" "render --set of a missing list item"
check "a bad --set writes no file" empty_dir "$T/work"

# An output folder that does not exist: exit 1, nothing left anywhere.
run render "$PLANE" -o nowhere/deeper/out.png
expect_rc 1 "render into a missing folder"
check "no folder created" [ ! -e nowhere ]
check "a failed write leaves nothing" empty_dir "$T/work"

# Interrupted (SIGINT, then SIGTERM): exit 1, no new file, an existing output untouched.
# 1600 × 1600 with 16 samples takes seconds, far longer than the 0.5 s before the signal.
for sig in INT TERM; do
    echo old >big.png
    "$CLI" render "$T/scenes/plane.yaml" --set render.resolution_x=1600 --set render.resolution_y=1600 \
        --set render.use_antialiasing=true --set render.antialiasing_samples=16 -o big.png \
        >"$T/out" 2>"$T/err" &
    pid=$!
    sleep 0.5
    kill -$sig $pid
    wait $pid
    RC=$?
    expect_rc 1 "render interrupted by SIG$sig"
    err_has "interrupted" "render interrupted by SIG$sig"
    check "SIG$sig leaves the existing output untouched" [ "$(cat big.png)" = old ]
    rm -f big.png
    check "SIG$sig leaves no temporary file" empty_dir "$T/work"
done

# Interrupted with --save-partial: exit 1 within a second of the signal, the finished tiles
# written as a complete PNG of the full size, no temporary file.
"$CLI" render "$T/scenes/plane.yaml" --set render.resolution_x=1600 --set render.resolution_y=1600 \
    --set render.use_antialiasing=true --set render.antialiasing_samples=16 --save-partial \
    -o partial.png >"$T/out" 2>"$T/err" &
pid=$!
sleep 0.5
start=$(date +%s%N)
kill -INT $pid
wait $pid
RC=$?
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
expect_rc 1 "render --save-partial interrupted"
err_has "wrote the finished tiles" "render --save-partial interrupted"
check "the interrupted render stops within a second (took ${elapsed_ms} ms)" [ "$elapsed_ms" -lt 1000 ]
check "the partial PNG has the full width" [ "$(be32 partial.png 16)" -eq 1600 ]
check "the partial PNG has the full height" [ "$(be32 partial.png 20)" -eq 1600 ]
rm -f partial.png
check "--save-partial leaves no temporary file" empty_dir "$T/work"

# ---- --region ----
run render "$PLANE" --region 10 5 42 29 -o region.png
expect_rc 0 "render --region"
check "region PNG width 32" [ "$(be32 region.png 16)" -eq 32 ]
check "region PNG height 24" [ "$(be32 region.png 20)" -eq 24 ]
run render "$PLANE" --region 47 35 48 36 -o corner.png
expect_rc 0 "render --region of the last pixel"
check "1 × 1 region" [ "$(be32 corner.png 16) $(be32 corner.png 20)" = "1 1" ]
run render "$PLANE" --region 0 0 48 36 -o whole.pfm
expect_rc 0 "render --region of the whole frame"
run render "$PLANE" -o full.pfm
check "a whole-frame region equals the frame" cmp -s whole.pfm full.pfm
rm -f ./*.png ./*.pfm
# 0 ≤ X0 < X1 ≤ 48 and 0 ≤ Y0 < Y1 ≤ 36, else exit 2.
for r in "0 0 49 10" "0 0 10 37" "10 0 10 5" "5 6 9 6" "20 0 10 5" "-1 0 4 4" "0 0 4" "a 0 4 4"; do
    # shellcheck disable=SC2086
    run render "$PLANE" --region $r -o badregion.png
    expect_rc 2 "--region $r"
done
check "a bad region writes no file" empty_dir "$T/work"

# ---- --stats ----
# Without OSA: one camera ray per pixel, 48·36 = 1728, and the plane fills the view so
# every pixel is one shading point; the lamp has no shadow: 0 shadow rays.
run render "$PLANE" --stats - -o s.png
expect_rc 0 "render --stats -"
for k in camera_rays shading_points shadow_rays adaptive_early_exits lamps seconds \
    load build render total peak_rss_bytes; do
    out_has "\"$k\":" "--stats JSON"
done
out_has '"lamps": *{ *"Lamp": *{ *"shadow_rays": *0 *}' "--stats lamps"
check "camera_rays = 48·36" [ "$(json_num camera_rays)" = 1728 ]
check "shading_points = 48·36" [ "$(json_num shading_points)" = 1728 ]
check "shadow_rays = 0" [ "$(json_num shadow_rays)" = 0 ]
check "peak_rss_bytes > 1 MB" [ "$(json_num peak_rss_bytes)" -gt 1000000 ]
check "--stats JSON is one object" [ "$(head -c 1 "$T/out")" = "{" ]
# With OSA (8 samples by default): 48·36·8 = 13824 camera rays; OSA 5: 8640; OSA 16: 27648.
run render "$PLANE" --set render.use_antialiasing=true --stats - -o s.png
check "camera_rays = 48·36·8" [ "$(json_num camera_rays)" = 13824 ]
run render "$PLANE" --set render.use_antialiasing=true --set render.antialiasing_samples=5 --stats - -o s.png
check "camera_rays = 48·36·5" [ "$(json_num camera_rays)" = 8640 ]
run render "$PLANE" --set render.use_antialiasing=true --set render.antialiasing_samples=16 --stats - -o s.png
check "camera_rays = 48·36·16" [ "$(json_num camera_rays)" = 27648 ]
# A region counts its own pixels: 32·24·8 = 6144.
run render "$PLANE" --set render.use_antialiasing=true --region 10 5 42 29 --stats - -o s.png
check "region camera_rays = 32·24·8" [ "$(json_num camera_rays)" = 6144 ]
# Shadow culling: soft ray shadows on the lone plane, lamp above it. Nothing can block a ray,
# so with culling every one of the 1728 calls is answered without rays; off traces all
# 1728·16 rays; verify traces them and agrees; the images are the same file.
SOFT="--set objects.Lamp.lamp.shadow_method=RAY_SHADOW --set objects.Lamp.lamp.shadow_ray_samples=4 --set objects.Lamp.lamp.shadow_soft_size=1 --set objects.Lamp.lamp.shadow_ray_sample_method=CONSTANT_QMC"
run render "$PLANE" $SOFT --stats - -o con.pfm
expect_rc 0 "render with soft shadows, culling on"
out_has '"shadow_calls_culled": *{ *"lit": *1728, *"occluded": *0 *}' "--stats culled calls"
out_has '"shadow_culling": *"on"' "--stats culling mode"
check "culled: shadow_rays = 0" [ "$(json_num shadow_rays)" = 0 ]
run render "$PLANE" $SOFT --shadow-culling off --stats - -o coff.pfm
expect_rc 0 "--shadow-culling off"
check "off: shadow_rays = 1728·16" [ "$(json_num shadow_rays)" = 27648 ]
check "off: shadow_calls = 1728" [ "$(json_num shadow_calls)" = 1728 ]
run render "$PLANE" $SOFT --shadow-culling verify --stats - -o cver.pfm
expect_rc 0 "--shadow-culling verify"
out_has '"shadow_culling": *"verify"' "--stats verify mode"
check "culling on, off and verify: the same image" cmp -s con.pfm coff.pfm
check "verify: the same image" cmp -s con.pfm cver.pfm
run render "$PLANE" $SOFT --set render.shadow_culling=OFF --stats - -o coff.pfm
check "render.shadow_culling=OFF traces" [ "$(json_num shadow_rays)" = 27648 ]
run render "$PLANE" --shadow-culling maybe -o bad.png
expect_rc 2 "--shadow-culling maybe"
err_has "expected on, off or verify" "--shadow-culling maybe"
run render "$PLANE" --set render.shadow_culling=MAYBE -o bad.png
expect_rc 2 "render.shadow_culling=MAYBE"
rm -f con.pfm coff.pfm cver.pfm
# To a file.
run render "$PLANE" --stats stats.json -o s.png
expect_rc 0 "render --stats FILE"
check "stats file camera_rays" grep -q '"camera_rays": *1728' stats.json
rm -f s.png stats.json

# ---- --progress lines ----
run render "$PLANE" --progress lines -o p.png
expect_rc 0 "render --progress lines"
i=10
prev=0
while [ $i -le 100 ]; do
    n=$(grep -n -E "(^|[^0-9])$i ?%" "$T/err" | head -n 1 | cut -d: -f1)
    if [ -n "$n" ] && [ "$n" -gt "$prev" ]; then ok; prev=$n; else bad "--progress lines: no '$i%' line after the previous one"; fi
    i=$((i + 10))
done
check "--progress lines: 10 lines" [ "$(grep -c '%' "$T/err")" -eq 10 ]
run render "$PLANE" --progress none -o p.png
check "--progress none prints nothing" [ ! -s "$T/err" ]
run render "$PLANE" --progress sometimes -o p.png
expect_rc 2 "--progress sometimes"
rm -f p.png

# ---- info ----
run info ../scenes/prims.yaml
expect_rc 0 "info"
for line in "Ball: 960 triangles" "Box: 12 triangles" "Sheet: 2 triangles" "Ico: 80 triangles" \
    "Mesh: 162 triangles" "lamp Lamp"; do
    out_has "$line" "info"
done
# 960 + 12 + 2 + 80 + 162 = 1216
out_has "triangles: 1216" "info total"
out_has "output 800 x 600" "info size (2.49 default 800 × 600 at 100 %)"
run info ../scenes/broken.yaml
expect_rc 2 "info of an invalid scene"
err_has "broken.yaml:5:51:" "info of an invalid scene"

echo "$PASS passed, $FAIL failed"
[ "$FAIL" -eq 0 ]
